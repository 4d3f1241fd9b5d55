//! The exceptions: one class per exit code of the CLI, with the CLI's message text.
//!
//! | class | exit code | core error |
//! |---|---|---|
//! | `OutputError` | 1 | an output could not be written ([`Error::Write`]), or anything else |
//! | `InvalidConfig` | 2 | a value out of range ([`Error::InvalidConfig`]) |
//! | `InvalidInput` | 3 | a bad map, robot or path file ([`Error::Read`], `Syntax`, `Invalid`, `UnsupportedGeometry`) |
//! | `StartInCollision` | 4 | the start or goal in collision or out of bounds ([`Error::Endpoint`]) |
//! | `OverBudget` | 5 | refused before planning: no path could be certified within the budget ([`Error::OverBudget`]) |
//!
//! All derive from `SlimepathError`, whose `exit_code` class attribute is the code. "No feasible
//! path" (exit 5) is a result, not an exception: a plan with `feasible` false; only a task refused
//! before any planning (start and goal too far apart to certify) raises `OverBudget`.
//!
//! The message is what the CLI prints after `error: `: the core error's text, and for a bad
//! start or goal the map it is about first (and the padding, when there is one), as
//! `slimepath plan` says it.

use pyo3::create_exception;
use pyo3::exceptions::PyException;
use pyo3::prelude::*;
use slimepath::task::Map;
use slimepath::Error;

create_exception!(_slimepath, SlimepathError, PyException, "Base of every slimepath error; `exit_code` is the CLI's.");
create_exception!(_slimepath, OutputError, SlimepathError, "Exit code 1: an output could not be written.");
create_exception!(_slimepath, InvalidConfig, SlimepathError, "Exit code 2: a value is out of its range.");
create_exception!(
    _slimepath,
    InvalidInput,
    SlimepathError,
    "Exit code 3: an invalid map, robot or path file (the message names file, line:column, field)."
);
create_exception!(
    _slimepath,
    StartInCollision,
    SlimepathError,
    "Exit code 4: the start or goal is in collision or outside the map bounds (says which and by how much)."
);
create_exception!(
    _slimepath,
    OverBudget,
    SlimepathError,
    "Exit code 5: refused before planning, as no path could be certified within the budget (says which, and the cap)."
);

/// The CLI's exit code for a core error (`slimepath`'s `code_of`).
pub fn exit_code(e: &Error) -> u8 {
    match e {
        Error::Read { .. } | Error::Syntax { .. } | Error::Invalid { .. } | Error::UnsupportedGeometry { .. } => 3,
        Error::Endpoint { .. } => 4,
        Error::InvalidConfig { .. } => 2,
        Error::OverBudget { .. } => 5,
        _ => 1,
    }
}

/// The exception for exit code `code` with `message`.
fn raise(code: u8, message: String) -> PyErr {
    match code {
        2 => InvalidConfig::new_err(message),
        3 => InvalidInput::new_err(message),
        4 => StartInCollision::new_err(message),
        5 => OverBudget::new_err(message),
        _ => OutputError::new_err(message),
    }
}

/// A core error as its exception. The core's messages already quote their source (`cannot
/// read: No such file or directory`), so the text is the error's own, as the CLI prints it.
pub fn to_py(e: &Error) -> PyErr {
    raise(exit_code(e), e.to_string())
}

/// A core error with `context` before it (`context: error`).
pub fn with_context(e: &Error, context: &str) -> PyErr {
    raise(exit_code(e), format!("{context}: {e}"))
}

/// A planning error as `slimepath plan` words it: a bad start or goal names the map (`with
/// start/goal` when the caller moved them, and the padding that grew the footprint).
pub fn planning_err(e: &Error, map: &Map, moved: bool, padding: f64) -> PyErr {
    if !matches!(e, Error::Endpoint { .. }) {
        return to_py(e);
    }
    let padded = if padding > 0.0 { format!(" (footprint padded by {padding} m)") } else { String::new() };
    let given = if moved { " with start/goal" } else { "" };
    with_context(e, &format!("{}{given}{padded}", map.path.display()))
}

/// `InvalidConfig` for keyword `field`, worded as the core's [`Error::InvalidConfig`].
pub fn config_err(field: &str, reason: &str) -> PyErr {
    to_py(&Error::config(field, reason))
}

/// `OutputError` with `message`.
pub fn output_err(message: &str) -> PyErr {
    OutputError::new_err(message.to_string())
}

/// Adds the classes to the module, each with its `exit_code`.
pub fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    let py = m.py();
    for (name, class, code) in [
        ("SlimepathError", py.get_type::<SlimepathError>(), None),
        ("OutputError", py.get_type::<OutputError>(), Some(1)),
        ("InvalidConfig", py.get_type::<InvalidConfig>(), Some(2)),
        ("InvalidInput", py.get_type::<InvalidInput>(), Some(3)),
        ("StartInCollision", py.get_type::<StartInCollision>(), Some(4)),
        ("OverBudget", py.get_type::<OverBudget>(), Some(5)),
    ] {
        class.setattr("exit_code", code)?;
        m.add(name, class)?;
    }
    Ok(())
}
