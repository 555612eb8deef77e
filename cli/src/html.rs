//! The report as one self-contained HTML page: the math as MathML (rendered
//! by the browser itself, no script, no network), the text's inline
//! Markdown (`$…$` math, `` `code` ``, `[text](link)`, backslash escapes)
//! turned into elements, everything else escaped.

use std::fmt::Write;

use pulldown_latex::config::DisplayMode;
use pulldown_latex::{Parser, RenderConfig, Storage, push_mathml};

/// `\sin^{2}` as `\,{\sin^{2}}\,`: the MathML converter binds the power
/// of an operator name after another factor to the space it inserts
/// (`<msup>` of three children, the 2 drawn as a subscript); as a group it
/// is one `<msup>`, with the spacing written out.
fn grouped_powers(latex: &str) -> String {
    let mut out = latex.to_string();
    for name in ["sin", "cos"] {
        for e in 2..=16 {
            let grouped = format!("\\,{{\\{name}^{{{e}}}}}\\,");
            out = out.replace(&format!("\\{name}^{{{e}}}"), &grouped);
            if e < 10 {
                out = out.replace(&format!("\\{name}^{e}"), &grouped);
            }
        }
    }
    out
}

/// MathML of one formula; `Err` names what the converter rejected.
pub fn mathml(latex: &str, block: bool) -> Result<String, String> {
    let latex = grouped_powers(latex);
    let storage = Storage::new();
    let events: Vec<_> = Parser::new(&latex, &storage).collect();
    if let Some(Err(e)) = events.iter().find(|e| e.is_err()) {
        return Err(e.to_string());
    }
    let config = RenderConfig {
        display_mode: if block {
            DisplayMode::Block
        } else {
            DisplayMode::Inline
        },
        ..RenderConfig::default()
    };
    let mut out = String::new();
    push_mathml(&mut out, events.into_iter(), config).map_err(|e| e.to_string())?;
    Ok(out)
}

/// A formula as MathML, or, when the converter rejects it, its LaTeX as
/// escaped code with the reason (visible, never silently dropped).
pub fn formula(latex: &str, block: bool) -> String {
    match mathml(latex, block) {
        Ok(m) => m,
        Err(why) => format!(
            "<code class=\"math-error\" title=\"{}\">{}</code>",
            escape(&why),
            escape(latex)
        ),
    }
}

/// Escapes the characters HTML gives a meaning to.
pub fn escape(text: &str) -> String {
    let mut out = String::with_capacity(text.len());
    for c in text.chars() {
        match c {
            '&' => out.push_str("&amp;"),
            '<' => out.push_str("&lt;"),
            '>' => out.push_str("&gt;"),
            '"' => out.push_str("&quot;"),
            '\'' => out.push_str("&#39;"),
            _ => out.push(c),
        }
    }
    out
}

/// Whether a link target is a relative path of the report's own files
/// (no scheme, no `javascript:`), the only links the report makes.
fn is_local(target: &str) -> bool {
    !target.contains(':') && !target.starts_with('/') && !target.starts_with("//")
}

/// One line of the report's inline Markdown as HTML.
pub fn inline(text: &str) -> String {
    let chars: Vec<char> = text.chars().collect();
    let mut out = String::new();
    let mut plain = String::new();
    let mut i = 0;
    let flush = |plain: &mut String, out: &mut String| {
        out.push_str(&escape(plain));
        plain.clear();
    };
    while i < chars.len() {
        match chars[i] {
            '\\' if i + 1 < chars.len() && chars[i + 1].is_ascii_punctuation() => {
                plain.push(chars[i + 1]);
                i += 2;
            }
            '$' => match find(&chars, i + 1, '$') {
                Some(end) => {
                    flush(&mut plain, &mut out);
                    let latex: String = chars[i + 1..end].iter().collect();
                    out.push_str(&formula(&latex, false));
                    i = end + 1;
                }
                None => {
                    plain.push('$');
                    i += 1;
                }
            },
            '`' => match find(&chars, i + 1, '`') {
                Some(end) => {
                    flush(&mut plain, &mut out);
                    let code: String = chars[i + 1..end].iter().collect();
                    let _ = write!(out, "<code>{}</code>", escape(&code));
                    i = end + 1;
                }
                None => {
                    plain.push('`');
                    i += 1;
                }
            },
            // `**strong**` and `*emphasis*`, when they close on the line.
            '*' => {
                let strong = chars.get(i + 1) == Some(&'*');
                let from = if strong { i + 2 } else { i + 1 };
                let close = find(&chars, from, '*')
                    .filter(|&end| !strong || chars.get(end + 1) == Some(&'*'))
                    .filter(|&end| end > from);
                match close {
                    Some(end) => {
                        flush(&mut plain, &mut out);
                        let inner: String = chars[from..end].iter().collect();
                        let tag = if strong { "strong" } else { "em" };
                        let _ = write!(out, "<{tag}>{}</{tag}>", inline(&inner));
                        i = end + if strong { 2 } else { 1 };
                    }
                    None => {
                        plain.push('*');
                        i += 1;
                    }
                }
            }
            '[' => {
                let link = find(&chars, i + 1, ']').and_then(|close| {
                    (chars.get(close + 1) == Some(&'('))
                        .then(|| find(&chars, close + 2, ')').map(|end| (close, end)))
                        .flatten()
                });
                match link {
                    Some((close, end)) => {
                        let label: String = chars[i + 1..close].iter().collect();
                        let target: String = chars[close + 2..end].iter().collect();
                        flush(&mut plain, &mut out);
                        if is_local(&target) {
                            let _ = write!(
                                out,
                                "<a href=\"{}\">{}</a>",
                                escape(&target),
                                inline(&label)
                            );
                        } else {
                            out.push_str(&inline(&label));
                        }
                        i = end + 1;
                    }
                    None => {
                        plain.push('[');
                        i += 1;
                    }
                }
            }
            c => {
                plain.push(c);
                i += 1;
            }
        }
    }
    flush(&mut plain, &mut out);
    out
}

/// Index of the next unescaped `close` at or after `from`.
fn find(chars: &[char], from: usize, close: char) -> Option<usize> {
    let mut k = from;
    while k < chars.len() {
        if chars[k] == '\\' && close != '$' && close != '`' {
            k += 2;
            continue;
        }
        if chars[k] == close {
            return Some(k);
        }
        k += 1;
    }
    None
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn formulas_become_mathml() {
        let m = mathml(
            "B(q) = \\begin{pmatrix} a & b \\\\ b & c \\end{pmatrix}",
            true,
        )
        .expect("converts");
        assert!(
            m.starts_with("<math") && m.contains("display=\"block\""),
            "{m}"
        );
        assert!(m.contains("<mtable") && !m.contains('$'), "{m}");
    }

    #[test]
    fn inline_markdown_is_turned_into_elements_and_the_rest_escaped() {
        let h = inline("mass $m_1$ & `code <x>` [SVG](plots/a.svg) \\<script\\>");
        assert!(h.contains("<math"), "{h}");
        assert!(h.contains("&amp; <code>code &lt;x&gt;</code>"), "{h}");
        assert!(h.contains("<a href=\"plots/a.svg\">SVG</a>"), "{h}");
        assert!(h.ends_with("&lt;script&gt;"), "{h}");
        // A link to anywhere but the report's own files keeps only its text.
        let h = inline("[x](javascript:alert(1))");
        assert!(!h.contains("href") && !h.contains("javascript"), "{h}");
        // Strong and emphasis, with math inside; a lone or escaped star is text.
        let h = inline("**Claim.** *Figure 6.1a.* The $q^*$ star * and \\*x\\*");
        assert!(
            h.starts_with("<strong>Claim.</strong> <em>Figure 6.1a.</em> The <math"),
            "{h}"
        );
        assert!(h.ends_with(" star * and *x*"), "{h}");
    }

    #[test]
    fn powers_of_sines_become_one_mathml_superscript() {
        let grouped = grouped_powers("d_{3}^{2} \\sin^{2} q_{3}");
        assert_eq!(grouped, "d_{3}^{2} \\,{\\sin^{2}}\\, q_{3}");
        // The power is a superscript of `sin` itself, not of a space,
        // with or without braces around the exponent.
        for formula in ["d_{3}^{2} \\sin^{2} q_{3}", "x + \\cos^2 q"] {
            let converted = mathml(formula, false).expect("converts");
            assert!(
                converted.contains("<msup><mi>sin</mi><mrow><mn>2</mn></mrow></msup>")
                    || converted.contains("<msup><mi>cos</mi><mrow><mn>2</mn></mrow></msup>"),
                "{converted}"
            );
            assert!(!converted.contains("<msup><mspace"), "{converted}");
        }
    }
}
