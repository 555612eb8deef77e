//! The plain-text notation of the experiments' measured quantities
//! (`K_P (z_d - z_e) - h_e,z [N]`, as the control crate names them for a
//! terminal) written for the report: the formulas as inline LaTeX, words
//! and units as text.

/// Greek names the quantities use, and their LaTeX.
const GREEK: &[(&str, &str)] = &[
    ("phi", "\\varphi"),
    ("theta", "\\vartheta"),
    ("psi", "\\psi"),
    ("Lambda", "\\Lambda"),
    ("lambda", "\\lambda"),
    ("omega", "\\omega"),
    ("rho", "\\rho"),
    ("pi", "\\pi"),
    ("tau", "\\tau"),
];

/// `name` as Markdown: runs of formula tokens in `$…$`, the rest as text.
pub fn quantity(name: &str) -> String {
    let mut out = String::new();
    let mut math: Vec<String> = Vec::new();
    let mut depth = 0i32;
    let mut pipes = 0usize;
    let mut tokens = name.split_whitespace().peekable();
    let mut after_interval = false;
    while let Some(token) = tokens.next() {
        // `[1.36, 4.0] s`: the unit of an interval.
        if std::mem::take(&mut after_interval) && ["s", "m", "rad"].contains(&token) {
            push_text(&mut out, token);
            continue;
        }
        // A unit or an interval in brackets stays text, whole.
        if token.starts_with('[') && depth == 0 {
            flush(&mut out, &mut math);
            let mut unit = token.to_string();
            while !unit.trim_end_matches([',', ':', ';']).ends_with(']') {
                match tokens.next() {
                    Some(next) => {
                        unit.push(' ');
                        unit.push_str(next);
                    }
                    None => break,
                }
            }
            after_interval = unit.contains(',');
            push_text(&mut out, &unit);
            continue;
        }
        let opened = depth > 0 || !pipes.is_multiple_of(2);
        if is_formula(token) || (opened && !math.is_empty()) {
            for c in token.chars() {
                match c {
                    '(' => depth += 1,
                    ')' => depth -= 1,
                    '|' => pipes += 1,
                    _ => {}
                }
            }
            let closed = depth <= 0 && pipes.is_multiple_of(2);
            let (body, tail) = if closed {
                split_punctuation(token)
            } else {
                (token, "")
            };
            let after_number = math.last().is_some_and(|m| m.parse::<f64>().is_ok());
            math.push(if after_number && ["s", "m", "rad"].contains(&body) {
                // `t_s = 1 s`: a unit after a number, upright.
                format!("\\,\\mathrm{{{body}}}")
            } else if is_formula(body) {
                latex(body)
            } else {
                format!("\\text{{{body}}}")
            });
            if !tail.is_empty() {
                flush(&mut out, &mut math);
                out.push_str(tail);
            }
        } else {
            flush(&mut out, &mut math);
            push_text(&mut out, token);
        }
    }
    flush(&mut out, &mut math);
    // `|x|` as `\lvert x \rvert`: a bare pipe would split a table cell.
    let mut open = true;
    let mut fixed = String::new();
    for c in out.chars() {
        if c == '|' {
            fixed.push_str(if open { "\\lvert " } else { " \\rvert" });
            open = !open;
        } else {
            fixed.push(c);
        }
    }
    fixed
}

fn push_text(out: &mut String, word: &str) {
    if !out.is_empty() {
        out.push(' ');
    }
    out.push_str(word);
}

/// Writes the pending formula tokens as one `$…$` (tokens that are only
/// operators stay text: `max error / max error`).
fn flush(out: &mut String, math: &mut Vec<String>) {
    if math.is_empty() {
        return;
    }
    let joined = math.join(" ").replace("} \\text{", " ");
    math.clear();
    if joined.chars().all(|c| "-+/*=".contains(c) || c == ' ') {
        push_text(out, &joined);
    } else {
        push_text(out, &format!("${joined}$"));
    }
}

/// `token` without a trailing `,` `:` `;`, and that punctuation.
fn split_punctuation(token: &str) -> (&str, &str) {
    let body = token.trim_end_matches([',', ':', ';']);
    (body, &token[body.len()..])
}

/// Whether a token is (part of) a formula: has a subscript, power,
/// operator or pipe, is one letter or a number, a Greek name, a symbol
/// with a digit index (`e1`, `g0`), or a function of such (`V(T)`).
fn is_formula(token: &str) -> bool {
    let bare = token.trim_matches(|c: char| "(),:;|".contains(c));
    if bare.is_empty() {
        return token.contains('|') || token.contains('(') || token.contains(')');
    }
    if token.contains(['_', '^', '=', '*', '|']) || ["-", "+", "/"].contains(&token) {
        return true;
    }
    let head = bare.split('(').next().unwrap_or(bare);
    let letters = head.trim_end_matches(|c: char| c.is_ascii_digit());
    bare.parse::<f64>().is_ok()
        || GREEK.iter().any(|(g, _)| *g == head)
        || (letters.len() == 1 && letters.chars().all(|c| c.is_ascii_alphabetic()))
        || (head.contains('/') && head.len() <= 12)
}

/// A formula token in LaTeX: `h_e,z` → `h_{e,z}`, `K_Pt` → `K_{Pt}`, `g0`
/// → `g_{0}`, `q*` → `q^*`, Greek names as letters.
fn latex(token: &str) -> String {
    let mut out = String::new();
    let chars: Vec<char> = token.chars().collect();
    let mut i = 0;
    // Whether the last thing written is a subscript (a second one joins it).
    let mut indexed = false;
    while i < chars.len() {
        let c = chars[i];
        if c.is_ascii_alphabetic() {
            indexed = false;
            let start = i;
            while i < chars.len() && chars[i].is_ascii_alphabetic() {
                i += 1;
            }
            let word: String = chars[start..i].iter().collect();
            match GREEK.iter().find(|(g, _)| *g == word) {
                // The joint rates as the terminal spells them.
                _ if word == "qd" => out.push_str("\\dot q"),
                _ if word == "qdd" => out.push_str("\\ddot q"),
                Some((_, tex)) => {
                    out.push_str(tex);
                    out.push(' ');
                }
                None if word.len() > 1 && !word.chars().all(|c| c.is_ascii_uppercase()) => {
                    out.push_str(&format!("\\mathrm{{{word}}}"))
                }
                None => out.push_str(&word),
            }
            // A digit index right after a name: `e1`, `g0`, `K_P2` is
            // handled by the subscript below.
            let digits = i;
            while i < chars.len() && chars[i].is_ascii_digit() {
                i += 1;
            }
            if i > digits {
                let index: String = chars[digits..i].iter().collect();
                out.push_str(&format!("_{{{index}}}"));
                indexed = true;
            }
            continue;
        }
        match c {
            '_' => {
                let start = i + 1;
                i = start;
                while i < chars.len() && (chars[i].is_ascii_alphanumeric() || chars[i] == ',') {
                    i += 1;
                }
                // A trailing comma is punctuation, not part of the index.
                while i > start && chars[i - 1] == ',' {
                    i -= 1;
                }
                let index: String = chars[start..i].iter().collect();
                // A second index (`e1_analytic`) joins the first: one
                // subscript `e_{1,analytic}`, never a double one.
                if indexed {
                    out.pop();
                    out.push_str(&format!(",\\mathrm{{{index}}}}}"));
                } else {
                    out.push_str(&format!("_{{{index}}}"));
                }
                indexed = true;
                continue;
            }
            '*' => out.push_str("^*"),
            _ => out.push(c),
        }
        indexed = false;
        i += 1;
    }
    out.trim_end().to_string()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn formulas_become_math_and_words_and_units_stay_text() {
        assert_eq!(
            quantity("K_P (z_d - z_e) - h_e,z [N]"),
            "$K_{P} (z_{d} - z_{e}) - h_{e,z}$ [N]"
        );
        assert_eq!(
            quantity("x_e(T), y_e(T) vs x_d [m]"),
            "$x_{e}(T)$, $y_{e}(T)$ vs $x_{d}$ [m]"
        );
        assert_eq!(
            quantity("e2 [m] vs ((1 - f)/f) g0 / K_P"),
            "$e_{2}$ [m] vs $((1 - f)/f) g_{0} / K_{P}$"
        );
        assert_eq!(
            quantity("max |x_e - x_d| before contact [m]"),
            "max $\\lvert x_{e} - x_{d} \\rvert$ before contact [m]"
        );
        assert_eq!(
            quantity("max tracking error phi [rad]"),
            "max tracking error $\\varphi$ [rad]"
        );
        assert_eq!(
            quantity("last-period max error / previous-period max error"),
            "last-period max error / previous-period max error"
        );
        assert_eq!(
            quantity("error-envelope decay rate [1/s], t in [1.360, 3.999] s"),
            "error-envelope decay rate [1/s], $t$ in [1.360, 3.999] s"
        );
        assert_eq!(
            quantity("e3 [rad] vs g3(q*)/K_P3"),
            "$e_{3}$ [rad] vs $g_{3}(q^*)/K_{P3}$"
        );
        assert_eq!(
            quantity("|qd(T)| [rad/s, m/s]"),
            "$\\lvert \\dot q(T) \\rvert$ [rad/s, m/s]"
        );
        assert_eq!(
            quantity("peak |tau1 - n1|, t_s = 1 s over t_s = 2 s"),
            "peak $\\lvert \\tau _{1} - n_{1} \\rvert$, $t_{s} = 1 \\,\\mathrm{s}$ over $t_{s} = 2 \\,\\mathrm{s}$"
        );
        assert_eq!(
            quantity("max |e1 - e1_analytic|"),
            "max $\\lvert e_{1} - e_{1,\\mathrm{analytic}} \\rvert$"
        );
    }
}
