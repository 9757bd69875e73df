//! The iceoryx2 domain of a test that runs components in separate processes: a name of its
//! own (`SPINE_IPC_DOMAIN`) and the check that nothing is left behind. Included with
//! `#[path = "common/domain.rs"] mod domain;` (it needs only spine-host).

use spine_host::Domain;
use std::path::PathBuf;

/// A domain named after the test and this process.
pub fn domain(prefix: &str, test: &str) -> Domain {
    Domain {
        name: Some(format!("spinetest-{prefix}-{test}-{}", std::process::id())),
    }
}

/// Asserts the domain has no files left apart from the `global_mgmt` file iceoryx2 keeps per
/// prefix, then removes it.
pub fn assert_clean(d: Domain) {
    let left: Vec<PathBuf> = d
        .files()
        .into_iter()
        .filter(|f| !f.to_string_lossy().ends_with(".global_mgmt"))
        .collect();
    assert_eq!(left, Vec::<PathBuf>::new());
    d.remove().unwrap();
}
