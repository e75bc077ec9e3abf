//! A bound on the parse tree of scene text, checked before parsing: the TOML parser keeps
//! every key and value as a spanned node (about 190 bytes each, measured), so a 4 MiB
//! file that is one long array of numbers took ~95 times its size while parsing. Counting
//! the bytes that open a value or a key first (`,`, `[`, `{`, `=` outside strings and
//! comments) bounds the nodes, and with them the memory, before anything is built.

use crate::error::{Error, Result};

/// Most keys and values a scene's text may have: 2¹⁸ = 262 144, about 15 000 triangle
/// emitters (17 each), so that the parse tree stays below about 50 MB whatever the file.
pub const MAX_SCENE_ITEMS: usize = 1 << 18;

/// An upper bound on the keys and values of TOML `text` over one: the number of `,`,
/// `[`, `{` and `=` outside strings (basic, literal, multi-line) and comments. Each
/// array element after the first follows a comma, each array or inline table opens
/// with a bracket, each key precedes an `=`.
#[must_use]
pub fn count_items(text: &str) -> usize {
    let b = text.as_bytes();
    let mut n = 0;
    let mut i = 0;
    while i < b.len() {
        match b[i] {
            b'#' => {
                while i < b.len() && b[i] != b'\n' {
                    i += 1;
                }
            }
            q @ (b'"' | b'\'') => {
                let triple = b.get(i + 1) == Some(&q) && b.get(i + 2) == Some(&q);
                i += if triple { 3 } else { 1 };
                while i < b.len() {
                    if q == b'"' && b[i] == b'\\' {
                        i += 2;
                        continue;
                    }
                    if b[i] == q
                        && (!triple || (b.get(i + 1) == Some(&q) && b.get(i + 2) == Some(&q)))
                    {
                        i += if triple { 2 } else { 0 };
                        break;
                    }
                    if !triple && b[i] == b'\n' {
                        break;
                    }
                    i += 1;
                }
            }
            b',' | b'[' | b'{' | b'=' => n += 1,
            _ => {}
        }
        i += 1;
    }
    n
}

/// Refuses text with more than [`MAX_SCENE_ITEMS`] keys and values.
///
/// # Errors
/// `scene: more than 262144 keys and values (N found) …`.
pub fn check(text: &str) -> Result<()> {
    let n = count_items(text);
    if n > MAX_SCENE_ITEMS {
        return Err(Error::invalid(
            "scene",
            format!(
                "more than {MAX_SCENE_ITEMS} keys and values ({n} found): \
                 at most about 15000 triangle emitters"
            ),
        ));
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn counts_the_openers_of_values_and_keys_only_outside_strings_and_comments() {
        assert_eq!(count_items("a = [1, 2, 3]"), 4, "=, [ and two commas");
        assert_eq!(
            count_items("t = \"a, b = [c]\""),
            1,
            "inside a basic string"
        );
        assert_eq!(count_items("t = 'a, [b]'"), 1, "inside a literal string");
        assert_eq!(
            count_items("t = \"\"\"a,\n\"b\", [c]\"\"\"\nx = 1"),
            2,
            "multi-line"
        );
        assert_eq!(
            count_items("t = \"q\\\", [\"\nx = 1"),
            2,
            "an escaped quote"
        );
        assert_eq!(count_items("# a, b = [c]\nx = {y = 1}"), 3, "a comment");
        assert_eq!(
            count_items("[[emitter]]\nshape = \"disk\""),
            3,
            "table headers count"
        );
    }

    #[test]
    fn a_text_of_too_many_values_is_refused_before_parsing() {
        let big = format!("x = [{}", "1,".repeat(MAX_SCENE_ITEMS));
        let e = check(&big).expect_err("refused");
        assert!(e.to_string().starts_with("scene: more than 262144"), "{e}");
        let ok = format!("x = [{}1]", "1,".repeat(MAX_SCENE_ITEMS - 2));
        assert!(check(&ok).is_ok(), "at the limit");
    }
}
