//! Public names of the project's enums (controllers, legs, joint models): each enum writes its
//! names once, in its `name()`, and `public_names!` derives `Display` and `FromStr` from it,
//! with an error that lists the accepted names.

use crate::error::Error;

/// The item of `all` whose `name_of` is `name`, or [`Error::Invalid`] naming `what` and listing
/// the names.
pub fn parse_name<T: Copy>(
    what: &str,
    name: &str,
    all: &[T],
    name_of: impl Fn(T) -> &'static str,
) -> Result<T, Error> {
    all.iter()
        .copied()
        .find(|&item| name_of(item) == name)
        .ok_or_else(|| {
            let names: Vec<&str> = all.iter().map(|&item| name_of(item)).collect();
            let expected = match names.split_last() {
                Some((last, [])) => last.to_string(),
                Some((last, rest)) => format!("{} or {last}", rest.join(", ")),
                None => String::new(),
            };
            Error::invalid(
                what,
                format!("unknown {what} {name:?}; expected {expected}"),
            )
        })
}

/// `Display` and `FromStr` for an enum with `const ALL` and `fn name(self) -> &'static str`;
/// `what` names the value in errors, and an optional `normalize` maps the input first (for
/// names that parse in any case).
macro_rules! public_names {
    ($t:ty, $what:literal) => {
        $crate::names::public_names!($t, $what, |name: &str| name.to_owned());
    };
    ($t:ty, $what:literal, $normalize:expr) => {
        impl std::fmt::Display for $t {
            fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
                f.write_str(self.name())
            }
        }

        impl std::str::FromStr for $t {
            type Err = $crate::error::Error;

            fn from_str(name: &str) -> Result<$t, $crate::error::Error> {
                $crate::names::parse_name($what, &($normalize)(name), &<$t>::ALL, |k| k.name())
            }
        }
    };
}
pub(crate) use public_names;
