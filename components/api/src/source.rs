//! Where a component comes from: the one way in for every kind of component, so that the
//! master never asks what it is talking to. A source can hold state (a loaded shared library,
//! an unpacked FMU folder, the name of a host process's service); [`Builtin`] is the source of
//! a component compiled into the program.

use crate::component::{Component, ComponentType, InstantiateArgs};
use crate::model_description::ModelDescription;
use crate::status::Fmi2Result;

/// A source of component instances: describes them without instantiating and instantiates
/// them (`fmi2Instantiate`). Shared between threads, so a study can build one system per
/// trial from the same sources.
pub trait ComponentSource: Send + Sync {
    /// What the source is, for messages: a built-in type name, an FMU path, a service name.
    fn name(&self) -> &str;

    /// The model description every instance reports.
    fn model_description(&self) -> &ModelDescription;

    /// `fmi2Instantiate`
    fn instantiate(&self, args: &InstantiateArgs) -> Fmi2Result<Box<dyn Component>>;

    /// An instance will be asked for soon: a source may start slow work that does not
    /// depend on the instance now (a host process), so that it overlaps the master's own
    /// set-up. Errors show at [`ComponentSource::instantiate`]. Default: nothing.
    fn prepare(&self) {}
}

/// A component type compiled into the program, with its description made once.
#[derive(Debug, Clone)]
pub struct Builtin {
    component_type: ComponentType,
    description: ModelDescription,
}

impl Builtin {
    pub fn new(component_type: ComponentType) -> Self {
        Self {
            description: (component_type.model_description)(),
            component_type,
        }
    }
}

impl ComponentSource for Builtin {
    fn name(&self) -> &str {
        self.component_type.name
    }

    fn model_description(&self) -> &ModelDescription {
        &self.description
    }

    fn instantiate(&self, args: &InstantiateArgs) -> Fmi2Result<Box<dyn Component>> {
        (self.component_type.instantiate)(args)
    }
}

impl std::fmt::Debug for dyn ComponentSource {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("ComponentSource")
            .field("name", &self.name())
            .finish()
    }
}
