//! Parsing the names of string-valued options: one macro, so that every enum parses the same
//! way (surrounding blanks and case ignored) and fails with the same [`NameError`] naming the
//! option, the value and the valid names.
//!
//! [`NameError`]: crate::error::NameError

/// `impl FromStr` for an enum from its names: `from_names!(Type, "option", "\"a\", \"b\"",
/// { "a" => Type::A, "b" | "bee" => Type::B })`.
macro_rules! from_names {
    ($ty:ty, $option:literal, $valid:literal, { $($($name:literal)|+ => $variant:expr),+ $(,)? }) => {
        impl std::str::FromStr for $ty {
            type Err = $crate::error::NameError;
            fn from_str(s: &str) -> Result<Self, Self::Err> {
                match s.trim().to_ascii_lowercase().as_str() {
                    $($($name)|+ => Ok($variant),)+
                    _ => Err($crate::error::NameError::new($option, s, $valid)),
                }
            }
        }
    };
}
