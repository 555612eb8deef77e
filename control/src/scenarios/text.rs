//! The scenarios' claims and set-ups are written once, as text with LaTeX
//! math between `$` (what the report typesets); [`plain`] turns them into
//! plain Unicode for a terminal (`π/6`, `K_P⁻¹`, `q̇_d`).

/// Plain Unicode of text with inline LaTeX math, for the commands the
/// scenario texts use.
pub fn plain(text: &str) -> String {
    let chars: Vec<char> = text.chars().filter(|c| *c != '$').collect();
    let mut out = String::with_capacity(chars.len());
    let mut i = 0;
    convert(&chars, &mut i, &mut out, false);
    out
}

/// Converts from `chars[*i]` until the end or, inside a group, its `}`.
fn convert(chars: &[char], i: &mut usize, out: &mut String, in_group: bool) {
    while *i < chars.len() {
        let c = chars[*i];
        *i += 1;
        match c {
            '}' if in_group => return,
            '{' | '}' => {}
            '\\' => command(chars, i, out),
            '^' => superscript(chars, i, out),
            '_' => {
                out.push('_');
                let sub = group(chars, i);
                if sub.contains(' ') || sub.contains('+') {
                    out.push('(');
                    out.push_str(&sub);
                    out.push(')');
                } else {
                    out.push_str(&sub);
                }
            }
            c => out.push(c),
        }
    }
}

/// The next argument: a `{…}` group, a command, or one character.
fn group(chars: &[char], i: &mut usize) -> String {
    let mut out = String::new();
    match chars.get(*i) {
        Some('{') => {
            *i += 1;
            convert(chars, i, &mut out, true);
        }
        Some('\\') => {
            *i += 1;
            command(chars, i, &mut out);
        }
        Some(&c) => {
            *i += 1;
            out.push(c);
        }
        None => {}
    }
    out
}

fn superscript(chars: &[char], i: &mut usize, out: &mut String) {
    // `^-1` (plain text) reads as `^{-1}`.
    let sup = if chars.get(*i) == Some(&'-') {
        let start = *i;
        *i += 1;
        while chars.get(*i).is_some_and(|c| c.is_ascii_digit()) {
            *i += 1;
        }
        chars[start..*i].iter().collect()
    } else {
        group(chars, i)
    };
    let mapped: Option<String> = sup
        .chars()
        .map(|c| match c {
            '-' => Some('⁻'),
            '1' => Some('¹'),
            '2' => Some('²'),
            '3' => Some('³'),
            'T' => Some('ᵀ'),
            '+' => Some('⁺'),
            '*' => Some('*'),
            _ => None,
        })
        .collect();
    match mapped {
        Some(m) => out.push_str(&m),
        None => {
            out.push_str("^(");
            out.push_str(&sup);
            out.push(')');
        }
    }
}

fn command(chars: &[char], i: &mut usize, out: &mut String) {
    let start = *i;
    while *i < chars.len() && chars[*i].is_ascii_alphabetic() {
        *i += 1;
    }
    let name: String = chars[start..*i].iter().collect();
    if name.is_empty() {
        // `\,`, `\ `, `\|`, `\{`…: a one-character command.
        if let Some(&c) = chars.get(*i) {
            *i += 1;
            out.push(match c {
                ',' | ' ' => ' ',
                '|' => '‖',
                c => c,
            });
        }
        return;
    }
    // A space after a command name only ends it.
    if chars.get(*i) == Some(&' ') && !matches!(name.as_str(), "sin" | "cos" | "max" | "min") {
        *i += 1;
    }
    let accent = match name.as_str() {
        "hat" => Some('\u{302}'),
        "bar" => Some('\u{304}'),
        "dot" => Some('\u{307}'),
        "ddot" => Some('\u{308}'),
        _ => None,
    };
    if let Some(mark) = accent {
        out.push_str(&group(chars, i));
        out.push(mark);
        return;
    }
    if name == "frac" {
        let (num, den) = (group(chars, i), group(chars, i));
        let wrap = |s: &str| {
            if s.contains(' ') {
                format!("({s})")
            } else {
                s.to_string()
            }
        };
        out.push_str(&format!("{}/{}", wrap(&num), wrap(&den)));
        return;
    }
    if name == "mathrm" {
        out.push_str(&group(chars, i));
        return;
    }
    let symbol = match name.as_str() {
        "pi" => "π",
        "omega" => "ω",
        "Delta" => "Δ",
        "Lambda" => "Λ",
        "lambda" => "λ",
        "phi" => "φ",
        "tau" => "τ",
        "sigma" => "σ",
        "rho" => "ρ",
        "times" => "×",
        "gg" => "≫",
        "ll" => "≪",
        "approx" => "≈",
        "pm" => "±",
        "le" => "≤",
        "ge" => "≥",
        other => other,
    };
    out.push_str(symbol);
}

#[cfg(test)]
mod tests {
    use super::plain;

    #[test]
    fn latex_becomes_readable_unicode() {
        assert_eq!(
            plain("$q_d = (\\pi/6, 0.1, \\pi/3)$"),
            "q_d = (π/6, 0.1, π/3)"
        );
        assert_eq!(plain("$K_P^{-1} g(q^*)$"), "K_P⁻¹ g(q*)");
        assert_eq!(plain("$\\hat B(q)$, $\\ddot q_d$"), "B̂(q), q̈_d");
        assert_eq!(plain("$K_{Pt} = 50$"), "K_Pt = 50");
        assert_eq!(plain("$\\frac{1 - f}{f} g_0$"), "(1 - f)/f g_0");
        assert_eq!(plain("$\\mathrm{diag}(1, 2)$"), "diag(1, 2)");
        assert_eq!(plain("$\\tau_{k+1} - \\tau_k$"), "τ_(k+1) - τ_k");
        assert_eq!(plain("$A \\sin \\omega t$"), "A sin ωt");
        assert_eq!(plain("$\\|B\\|$ $J_A^{+}$"), "‖B‖ J_A⁺");
        assert_eq!(plain("B(q*)^-1 p"), "B(q*)⁻¹ p");
    }
}
