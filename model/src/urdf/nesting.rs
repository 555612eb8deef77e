//! How deep a document nests its elements, measured on the text before any
//! XML parser reads it: roxmltree and urdf-rs both read elements
//! recursively, and a hostile file nested 5 000 deep overflows the stack
//! and aborts the process, which no `Result` can catch.
//!
//! The scan knows just enough XML to count start and end tags: it skips
//! comments, CDATA sections, processing instructions, the DOCTYPE and
//! quoted attribute values. On a well-formed document it counts what the
//! parsers see; on a malformed one it counts at least what they see before
//! the first fault, where they stop. An entity a DOCTYPE declares with
//! markup in its value (`<!ENTITY e "<a>…">`) would nest elements the scan
//! cannot see, so it is an error (urdfdom expands no declared entity).

use super::UrdfError;

/// How deep elements may nest (`<robot>` is level 1). A URDF needs about
/// ten levels (a `<gazebo>` plugin's settings perhaps twenty); roxmltree
/// and urdf-rs read a few hundred in well under a 2 MiB thread stack.
pub(crate) const MAX_DEPTH: usize = 256;

/// The first element nested deeper than [`MAX_DEPTH`], or entity declared
/// with markup, as an error naming its line.
pub(crate) fn check(text: &str) -> Result<(), UrdfError> {
    let bytes = text.as_bytes();
    let line = |at: usize| 1 + bytes[..at].iter().filter(|&&b| b == b'\n').count();
    let mut depth = 0usize;
    let mut at = 0;
    while let Some(k) = find(bytes, at, b"<") {
        let rest = &bytes[k..];
        at = if rest.starts_with(b"<!--") {
            after(bytes, k + 4, b"-->")
        } else if rest.starts_with(b"<![CDATA[") {
            after(bytes, k + 9, b"]]>")
        } else if rest.starts_with(b"<?") {
            after(bytes, k + 2, b"?>")
        } else if rest.starts_with(b"<!") {
            doctype(bytes, k).map_err(|entity| {
                UrdfError::new(format!(
                    "the DOCTYPE declares an entity with markup in its value (line {}), which urdfdom does not expand: write its elements out",
                    line(entity)
                ))
            })?
        } else if rest.starts_with(b"</") {
            depth = depth.saturating_sub(1);
            after(bytes, k + 2, b">")
        } else {
            depth += 1;
            if depth > MAX_DEPTH {
                let name = &rest[1..];
                let end = name
                    .iter()
                    .position(|b| b.is_ascii_whitespace() || matches!(b, b'/' | b'>'))
                    .unwrap_or(name.len());
                return Err(UrdfError::new(format!(
                    "`<{}>` (line {}) is nested more than {MAX_DEPTH} elements deep: no URDF needs that many levels, and reading them could overflow the stack",
                    String::from_utf8_lossy(&name[..end]),
                    line(k)
                )));
            }
            let end = tag_end(bytes, k + 1);
            if end >= 2 && bytes[end - 2] == b'/' {
                depth -= 1;
            }
            end
        };
    }
    Ok(())
}

/// Where `needle` next starts at or after `from`.
fn find(bytes: &[u8], from: usize, needle: &[u8]) -> Option<usize> {
    bytes
        .get(from..)?
        .windows(needle.len())
        .position(|w| w == needle)
        .map(|k| from + k)
}

/// Just after the next `needle` at or after `from` (the end if none).
fn after(bytes: &[u8], from: usize, needle: &[u8]) -> usize {
    find(bytes, from, needle).map_or(bytes.len(), |k| k + needle.len())
}

/// Just after the quoted string that opens at `at` (the end if unclosed).
fn after_quoted(bytes: &[u8], at: usize) -> usize {
    after(bytes, at + 1, &bytes[at..=at])
}

/// Just after the `>` that closes the tag from `from`, past quoted values.
fn tag_end(bytes: &[u8], from: usize) -> usize {
    let mut at = from;
    while at < bytes.len() {
        match bytes[at] {
            b'"' | b'\'' => at = after_quoted(bytes, at),
            b'>' => return at + 1,
            _ => at += 1,
        }
    }
    bytes.len()
}

/// Just after the `<!…>` declaration at `start` (a DOCTYPE with its
/// internal subset in `[…]`), or where the value of an `<!ENTITY …>` in it
/// with markup (`<`, or `&` that could make one) starts.
fn doctype(bytes: &[u8], start: usize) -> Result<usize, usize> {
    let mut brackets = 0usize;
    let mut in_entity = false;
    let mut at = start + 2;
    while at < bytes.len() {
        match bytes[at] {
            b'"' | b'\'' => {
                let end = after_quoted(bytes, at);
                if in_entity && bytes[at..end].iter().any(|&b| b == b'<' || b == b'&') {
                    return Err(at);
                }
                at = end;
            }
            b'<' if bytes[at..].starts_with(b"<!--") => at = after(bytes, at + 4, b"-->"),
            b'<' => {
                in_entity = brackets > 0 && bytes[at..].starts_with(b"<!ENTITY");
                at += 1;
            }
            b'[' => {
                brackets += 1;
                at += 1;
            }
            b']' => {
                brackets = brackets.saturating_sub(1);
                at += 1;
            }
            b'>' if brackets == 0 => return Ok(at + 1),
            b'>' => {
                in_entity = false;
                at += 1;
            }
            _ => at += 1,
        }
    }
    Ok(bytes.len())
}

#[cfg(test)]
mod tests {
    use super::{MAX_DEPTH, check};

    fn nested(depth: usize) -> String {
        format!("{}{}", "<a x='>'>".repeat(depth), "</a>".repeat(depth))
    }

    #[test]
    fn counts_elements_not_markup_that_looks_like_them() {
        assert!(check(&nested(MAX_DEPTH)).is_ok());
        let err = check(&format!("\n{}", nested(MAX_DEPTH + 1))).unwrap_err();
        assert!(err.to_string().contains("line 2"), "{err}");
        // Empty elements, siblings, comments, CDATA, PIs and a DOCTYPE do
        // not nest.
        let flat = format!(
            "<?xml version=\"1.0\"?><!DOCTYPE r [<!ENTITY pi \"3.14\"><!-- <a> -->]><r>{}</r>",
            "<a/><b c=\"/\"></b><!-- <c> --><![CDATA[<d>]]><?p <e>?>".repeat(10 * MAX_DEPTH)
        );
        assert!(check(&flat).is_ok());
    }

    #[test]
    fn an_entity_with_markup_is_an_error() {
        for value in ["\"<a><a></a></a>\"", "'&#60;a>'"] {
            let text = format!("<!DOCTYPE r [\n<!ENTITY e {value}>]><r>&e;</r>");
            let err = check(&text).unwrap_err().to_string();
            assert!(
                err.contains("entity with markup") && err.contains("line 2"),
                "{err}"
            );
        }
        // A system identifier is quoted outside the internal subset, an
        // attribute default is no entity.
        assert!(check("<!DOCTYPE robot SYSTEM \"urdf.dtd\"><robot/>").is_ok());
        let default = "<!DOCTYPE r [<!ATTLIST r a CDATA \"&amp;\">]><r/>";
        assert!(check(default).is_ok());
    }
}
