//! The `schema` tag of every JSON document the command line writes or reads. A module of its
//! own, below [`config`](crate::config) (which checks the tag of a JSON configuration) and
//! [`output`](crate::output) (which writes it), so that neither imports the other.

/// Version of every command's JSON documented in [`output`](crate::output).
pub const VERSION: u32 = 1;

/// The `schema` field of `command`'s JSON (`command` with `-` for spaces, e.g.
/// `boundary-cd`, `od-estimate`).
#[must_use]
pub fn schema(command: &str) -> String {
    format!("nutate/{command}/{VERSION}")
}
