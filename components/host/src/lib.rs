//! A co-simulation component in a process of its own, reached over iceoryx2 shared memory.
//!
//! - [`protocol`]: the fixed-layout request and response headers and the word slices that
//!   carry values, value references and bytes;
//! - [`endpoint`]: the iceoryx2 domain and the three services of one host;
//! - [`server`]: the host's loop, serving any [`spine_api::ComponentSource`];
//! - [`connection`]: the master's end of one host (spawn or attach, handshake, round trips
//!   with timeout and liveness checks);
//! - [`proxy`]: [`RemoteComponent`], the [`spine_api::Component`] the master steps;
//! - [`source`]: [`RemoteSource`], the [`spine_api::ComponentSource`] that makes them;
//! - [`pool`]: a source's spawned hosts that serve no instance now, reused for its next.
//!
//! The physics crates know nothing of this; see `docs/process.md`.

pub mod connection;
pub mod endpoint;
pub mod pool;
pub mod protocol;
pub mod proxy;
pub mod server;
pub mod source;

pub use connection::{
    locate_host, HostCommand, ProcessSettings, HOST_ENV, HOST_PROGRAM, HOST_SUBCOMMAND,
};
pub use endpoint::{Domain, Endpoint, DOMAIN_ENV};
pub use proxy::RemoteComponent;
pub use server::{serve, ServeSettings};
pub use source::RemoteSource;
