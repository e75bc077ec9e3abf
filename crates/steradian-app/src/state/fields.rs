//! Reading saved state that is only partly readable: the entries of a damaged state file
//! one by one, and the fields of one saved value (a RON struct) one by one, so that one
//! bad entry or field costs only itself.

use std::cell::RefCell;
use std::collections::BTreeMap;

use serde::de::{DeserializeSeed, Deserializer, MapAccess, Visitor};

/// How much of one saved value [`load_fields`] could read.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum Loaded {
    /// The whole value was read.
    Whole,
    /// Read field by field: the fields named in `unreadable` keep their defaults, every
    /// other field was read; `cut` when the text ends inside the value (what followed the
    /// last readable field is lost).
    Partial {
        /// The fields that could not be read, by name.
        unreadable: Vec<String>,
        /// Whether the value's text was cut short.
        cut: bool,
    },
    /// Nothing could be read (not a RON struct); the defaults stay.
    Unreadable,
}

/// Reads one saved value (a RON struct such as `(lang: En, zoom: 1.5)`) through
/// `try_load`, field by field when the whole value does not load.
///
/// `try_load(text)` loads `text` into its target and says whether that worked (a failed
/// call must leave the target as it was). The whole text is tried first; when that fails,
/// the struct's fields are split off as raw RON text and added one at a time, keeping
/// each field that still loads and naming each that does not. A truncated struct keeps
/// the fields before the cut, less the last one when nothing follows it (it may be cut
/// short). The target's type must fill missing fields with defaults (`#[serde(default)]`).
#[must_use = "the result says what could not be read"]
pub fn load_fields(text: &str, mut try_load: impl FnMut(&str) -> bool) -> Loaded {
    if try_load(text) {
        return Loaded::Whole;
    }
    let Some((fields, cut)) = raw_fields(text) else {
        return Loaded::Unreadable;
    };
    let mut accepted = String::new();
    let mut bad = Vec::new();
    for (name, raw) in fields {
        let candidate = format!("{accepted}{name}:{raw},");
        if try_load(&format!("({candidate})")) {
            accepted = candidate;
        } else {
            bad.push(name);
        }
    }
    // Leave the target at exactly the accepted fields.
    try_load(&format!("({accepted})"));
    Loaded::Partial {
        unreadable: bad,
        cut,
    }
}

/// The fields of a RON struct as (name, raw RON text) pairs, in order, and whether the
/// struct was cut short (or broken by a syntax error); `None` when the text does not
/// start as a struct. For a struct cut short, the fields read before the error, less a
/// last one that ends the text.
#[must_use]
pub fn raw_fields(text: &str) -> Option<(Vec<(String, String)>, bool)> {
    let got = RefCell::new(Vec::new());
    let result = ron::Deserializer::from_str(text)
        .map_err(|_| ())
        .and_then(|mut de| {
            FieldsSeed(&got)
                .deserialize(&mut de)
                .map_err(|_| ())
                .and_then(|()| de.end().map_err(|_| ()))
        });
    let mut fields = got.into_inner();
    if result.is_err() {
        if fields.is_empty() && !text.trim_start().starts_with('(') {
            return None;
        }
        let tail = text.trim_end();
        if fields
            .last()
            .is_some_and(|(_, raw): &(String, String)| tail.ends_with(raw.trim_end()))
        {
            fields.pop();
        }
    }
    Some((fields, result.is_err()))
}

/// Collects a struct's fields into the shared list as they are read, so that the ones
/// before a syntax error survive it.
struct FieldsSeed<'a>(&'a RefCell<Vec<(String, String)>>);

impl<'de> DeserializeSeed<'de> for FieldsSeed<'_> {
    type Value = ();

    fn deserialize<D: Deserializer<'de>>(self, d: D) -> Result<(), D::Error> {
        d.deserialize_struct("", &[], self)
    }
}

impl<'de> Visitor<'de> for FieldsSeed<'_> {
    type Value = ();

    fn expecting(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str("a struct of named fields")
    }

    fn visit_map<A: MapAccess<'de>>(self, mut map: A) -> Result<(), A::Error> {
        while let Some((name, raw)) = map.next_entry::<String, Box<ron::value::RawValue>>()? {
            self.0
                .borrow_mut()
                .push((name, raw.get_ron().trim().to_owned()));
        }
        Ok(())
    }
}

/// What [`read_entries`] found in a state file's text.
#[derive(Debug, Clone, Default, PartialEq, Eq)]
pub struct Entries {
    /// The readable entries, key → value text.
    pub kv: BTreeMap<String, String>,
    /// What could not be read, one short phrase each (empty for a clean file).
    pub problems: Vec<String>,
}

/// Reads the entries of a state file: a RON map of strings, `{ "key": "value", ... }`
/// (the layout eframe writes). A clean file is read by `ron`; a damaged one (garbage,
/// truncated, not UTF-8) entry by entry, each line that does not hold a readable
/// `"key": "value"` pair skipped and counted, so every readable entry is kept.
#[must_use]
pub fn read_entries(bytes: &[u8]) -> Entries {
    if let Ok(text) = std::str::from_utf8(bytes) {
        if text.trim().is_empty() {
            return Entries {
                kv: BTreeMap::new(),
                problems: vec!["the file is empty".into()],
            };
        }
        if let Ok(kv) = ron::from_str::<BTreeMap<String, String>>(text) {
            return Entries {
                kv,
                problems: Vec::new(),
            };
        }
    }
    scan_entries(bytes)
}

/// The entry-by-entry reader of [`read_entries`] for a damaged file.
fn scan_entries(bytes: &[u8]) -> Entries {
    let mut out = Entries::default();
    let mut skipped_lines = 0usize;
    let mut bad_keys = Vec::new();
    let mut i = skip_space(bytes, 0);
    if bytes.get(i) == Some(&b'{') {
        i += 1;
    }
    loop {
        i = skip_space_and_commas(bytes, i);
        match bytes.get(i) {
            None => break,
            Some(b'}') => {
                i = skip_space(bytes, i + 1);
                if i < bytes.len() {
                    out.problems.push("text after the closing brace".into());
                }
                break;
            }
            _ => {}
        }
        match entry_at(bytes, i) {
            Ok((key, value, next)) => {
                match (decode(key), decode(value)) {
                    (Some(k), Some(v)) => {
                        out.kv.insert(k, v);
                    }
                    (Some(k), None) => bad_keys.push(k),
                    _ => skipped_lines += 1,
                }
                i = next;
            }
            Err(Cut::End) => {
                out.problems.push("the file ends inside an entry".into());
                break;
            }
            Err(Cut::InValue(key, partial)) => {
                // The value's text up to the cut: its struct is then read field by field.
                if let (Some(k), Some(v)) = (decode(key), decode(&close_literal(partial))) {
                    out.problems.push(format!("the file ends inside {k}"));
                    out.kv.insert(k, v);
                } else {
                    out.problems.push("the file ends inside an entry".into());
                }
                break;
            }
            Err(Cut::Syntax) => {
                skipped_lines += 1;
                // Resynchronise at the next line: the layout has one entry per line.
                match bytes[i..].iter().position(|&b| b == b'\n') {
                    Some(n) => i += n + 1,
                    None => break,
                }
            }
        }
    }
    if !bad_keys.is_empty() {
        out.problems
            .push(format!("unreadable text in {}", bad_keys.join(", ")));
    }
    if skipped_lines > 0 {
        out.problems.push(format!(
            "{skipped_lines} unreadable line{}",
            if skipped_lines == 1 { "" } else { "s" }
        ));
    }
    if out.problems.is_empty() {
        out.problems.push("not the layout of a state file".into());
    }
    out
}

enum Cut<'a> {
    /// The text ends before the entry's value starts.
    End,
    /// Not an entry here.
    Syntax,
    /// The text ends inside the value: the key's literal and the value's text so far.
    InValue(&'a [u8], &'a [u8]),
}

/// A string literal cut short, closed: a trailing lone backslash dropped, a quote added.
fn close_literal(partial: &[u8]) -> Vec<u8> {
    let mut v = partial.to_vec();
    let trailing = v.iter().rev().take_while(|&&b| b == b'\\').count();
    if trailing % 2 == 1 {
        v.pop();
    }
    v.push(b'"');
    v
}

/// One `"key": "value"` pair at `i`: the two literals (quotes included) and the index after.
fn entry_at(bytes: &[u8], i: usize) -> Result<(&[u8], &[u8], usize), Cut<'_>> {
    let (key, j) = literal_at(bytes, i)?;
    let j = skip_space(bytes, j);
    match bytes.get(j) {
        Some(b':') => {}
        Some(_) => return Err(Cut::Syntax),
        None => return Err(Cut::End),
    }
    let j = skip_space(bytes, j + 1);
    match literal_at(bytes, j) {
        Ok((value, k)) => Ok((key, value, k)),
        Err(Cut::End) if j < bytes.len() => Err(Cut::InValue(key, &bytes[j..])),
        Err(e) => Err(e),
    }
}

/// A RON string literal starting at `i` (quotes included) and the index after it.
fn literal_at(bytes: &[u8], i: usize) -> Result<(&[u8], usize), Cut<'_>> {
    match bytes.get(i) {
        Some(b'"') => {}
        Some(_) => return Err(Cut::Syntax),
        None => return Err(Cut::End),
    }
    let mut j = i + 1;
    while let Some(&b) = bytes.get(j) {
        match b {
            b'\\' => j += 2,
            b'"' => return Ok((&bytes[i..=j], j + 1)),
            _ => j += 1,
        }
    }
    Err(Cut::End)
}

/// The string a RON literal stands for; `None` when it is not UTF-8 or not a literal.
fn decode(literal: &[u8]) -> Option<String> {
    ron::from_str::<String>(std::str::from_utf8(literal).ok()?).ok()
}

fn skip_space(bytes: &[u8], mut i: usize) -> usize {
    while bytes.get(i).is_some_and(u8::is_ascii_whitespace) {
        i += 1;
    }
    i
}

fn skip_space_and_commas(bytes: &[u8], mut i: usize) -> usize {
    while bytes
        .get(i)
        .is_some_and(|b| b.is_ascii_whitespace() || *b == b',')
    {
        i += 1;
    }
    i
}

#[cfg(test)]
mod tests {
    use super::*;

    #[derive(Debug, Default, PartialEq, serde::Deserialize)]
    #[serde(default)]
    struct Toy {
        lang: ToyLang,
        zoom: f32,
        name: String,
    }

    #[derive(Debug, Default, PartialEq, serde::Deserialize)]
    enum ToyLang {
        #[default]
        Ru,
        En,
    }

    fn load(text: &str) -> (Toy, Loaded) {
        let mut toy = Toy::default();
        let loaded = load_fields(text, |t| match ron::from_str::<Toy>(t) {
            Ok(v) => {
                toy = v;
                true
            }
            Err(_) => false,
        });
        (toy, loaded)
    }

    #[test]
    fn a_bad_field_costs_only_itself() {
        let (toy, loaded) = load(r#"(lang: Klingon, zoom: 1.5, name: "x")"#);
        assert_eq!(
            toy,
            Toy {
                lang: ToyLang::Ru,
                zoom: 1.5,
                name: "x".into()
            },
            "zoom and name kept"
        );
        assert_eq!(
            loaded,
            Loaded::Partial {
                unreadable: vec!["lang".into()],
                cut: false
            },
            "lang named"
        );
        let (toy, loaded) = load("(lang: En, zoom: 2.0)");
        assert_eq!(
            (toy.lang, loaded),
            (ToyLang::En, Loaded::Whole),
            "a clean value"
        );
    }

    #[test]
    fn a_cut_value_keeps_the_fields_before_the_cut_but_not_a_possibly_cut_last_one() {
        // "1.2" may be the start of "1.25": dropped.
        let (toy, loaded) = load("(lang: En, zoom: 1.2");
        assert_eq!(
            (toy.lang, toy.zoom),
            (ToyLang::En, 0.0),
            "lang kept, zoom dropped"
        );
        assert_eq!(
            loaded,
            Loaded::Partial {
                unreadable: vec![],
                cut: true
            },
            "cut"
        );
        // A comma after the last field: it is whole.
        let (toy, _) = load(r#"(lang: En, zoom: 1.2, name: "ab"#);
        assert!((toy.zoom - 1.2).abs() < 1e-6, "zoom kept: {}", toy.zoom);
        assert_eq!(load("[1, 2]").1, Loaded::Unreadable, "not a struct");
        assert_eq!(load("").1, Loaded::Unreadable, "empty");
    }

    #[test]
    fn damaged_files_keep_every_readable_entry() {
        let clean = b"{\n    \"a\": \"(x:1)\",\n    \"b\": \"(y:\\\"q\\\")\",\n}\n";
        let e = read_entries(clean);
        assert!(e.problems.is_empty(), "clean: {:?}", e.problems);
        assert_eq!(e.kv["b"], "(y:\"q\")", "escapes decoded");

        // A garbage line between two entries.
        let garbled = b"{\n    \"a\": \"(x:1)\",\n  \x01\x02 garbage\n    \"b\": \"(y:2)\",\n}";
        let e = read_entries(garbled);
        assert_eq!(e.kv.len(), 2, "both entries: {e:?}");
        assert!(e.problems[0].contains("1 unreadable line"), "{e:?}");

        // Not UTF-8 inside one value: that entry alone is lost, and named.
        let bad = b"{\n    \"a\": \"(x:\xff)\",\n    \"b\": \"(y:2)\",\n}";
        let e = read_entries(bad);
        assert_eq!(e.kv.keys().collect::<Vec<_>>(), vec!["b"], "{e:?}");
        assert!(e.problems[0].contains("unreadable text in a"), "{e:?}");

        // Cut inside a value: the value so far (with a lone backslash dropped).
        let cut = b"{\n    \"a\": \"(x:1)\",\n    \"b\": \"(y:\\\"q\\";
        let e = read_entries(cut);
        assert_eq!(e.kv["b"], "(y:\"q", "the value up to the cut");
        assert!(e.problems[0].contains("ends inside b"), "{e:?}");

        assert!(read_entries(b"").problems[0].contains("empty"), "empty");
    }
}
