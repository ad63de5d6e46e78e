//! The FMI 2.0 co-simulation call sequence (FMI 2.0.4, section 4.2.4): which function may be
//! called in which state. An illegal call is refused with fmi2Error and a log line; it does not
//! change the state.

use serde::{Deserialize, Serialize};

#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub enum ModelState {
    Instantiated,
    InitializationMode,
    StepComplete,
    StepFailed,
    Terminated,
    Error,
    Fatal,
}

impl ModelState {
    fn bit(self) -> u16 {
        match self {
            ModelState::Instantiated => 1,
            ModelState::InitializationMode => 2,
            ModelState::StepComplete => 4,
            ModelState::StepFailed => 8,
            ModelState::Terminated => 16,
            ModelState::Error => 32,
            ModelState::Fatal => 64,
        }
    }

    pub fn name(self) -> &'static str {
        match self {
            ModelState::Instantiated => "Instantiated",
            ModelState::InitializationMode => "InitializationMode",
            ModelState::StepComplete => "StepComplete",
            ModelState::StepFailed => "StepFailed",
            ModelState::Terminated => "Terminated",
            ModelState::Error => "Error",
            ModelState::Fatal => "Fatal",
        }
    }
}

const INSTANTIATED: u16 = 1;
const INIT: u16 = 2;
const STEP_COMPLETE: u16 = 4;
const STEP_FAILED: u16 = 8;
const TERMINATED: u16 = 16;
const ERROR: u16 = 32;

/// Every state but Fatal.
const ANY_BUT_FATAL: u16 = INSTANTIATED | INIT | STEP_COMPLETE | STEP_FAILED | TERMINATED | ERROR;

/// The functions whose call sequence is checked, with the states they are allowed in.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Call {
    SetDebugLogging,
    SetupExperiment,
    EnterInitializationMode,
    ExitInitializationMode,
    Terminate,
    Reset,
    Get,
    Set,
    FmuState,
    DoStep,
    GetStatus,
    Unsupported,
}

impl Call {
    fn allowed(self) -> u16 {
        match self {
            Call::SetDebugLogging | Call::Reset | Call::FmuState | Call::Unsupported => ANY_BUT_FATAL,
            Call::SetupExperiment | Call::EnterInitializationMode => INSTANTIATED,
            Call::ExitInitializationMode => INIT,
            Call::Terminate => STEP_COMPLETE | STEP_FAILED,
            Call::Get => INIT | STEP_COMPLETE | STEP_FAILED | TERMINATED | ERROR,
            Call::Set => INSTANTIATED | INIT | STEP_COMPLETE,
            Call::DoStep => STEP_COMPLETE,
            Call::GetStatus => STEP_COMPLETE | STEP_FAILED | TERMINATED,
        }
    }

    pub fn is_allowed_in(self, state: ModelState) -> bool {
        self.allowed() & state.bit() != 0
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_co_simulation_sequence() {
        use ModelState::*;
        assert!(Call::SetupExperiment.is_allowed_in(Instantiated));
        assert!(!Call::SetupExperiment.is_allowed_in(StepComplete));
        assert!(!Call::DoStep.is_allowed_in(Instantiated));
        assert!(!Call::DoStep.is_allowed_in(InitializationMode));
        assert!(Call::DoStep.is_allowed_in(StepComplete));
        assert!(!Call::DoStep.is_allowed_in(Terminated));
        assert!(!Call::Get.is_allowed_in(Instantiated));
        assert!(Call::Get.is_allowed_in(Error));
        assert!(!Call::Set.is_allowed_in(Terminated));
        assert!(!Call::Reset.is_allowed_in(Fatal));
        assert!(!Call::ExitInitializationMode.is_allowed_in(Instantiated));
    }
}
