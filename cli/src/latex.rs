//! LaTeX for the report: matrices of expressions, numbers, DH entries.

use symdyn_expr::Expr;
use symdyn_model::Angle;

use crate::closed_form::ExprMatrix;

/// Longest LaTeX of one entry the report prints; longer entries are named
/// with their size instead, so a 6-DoF robot's report stays readable.
pub const MAX_ENTRY_CHARS: usize = 1500;

/// An expression's LaTeX with its decimals rounded to six significant
/// digits for reading (`0.44999999999999996` → `0.45`), or a note of its
/// size when it is too long to read.
pub fn expr(e: Expr) -> String {
    // The printer writes a tree: a graph with shared subexpressions can be
    // exponentially larger written out, so its size is measured first.
    let size = tree_size(e, MAX_ENTRY_CHARS);
    if size > MAX_ENTRY_CHARS / 4 {
        return format!(
            "\\text{{(an expression of more than {} terms: in the generated code, counted in appendix A)}}",
            MAX_ENTRY_CHARS / 4
        );
    }
    // Collected like a hand derivation when it expands to a readable size;
    // else the engine's form, where `\sin{\left(q_{1} \right)}` reads as
    // `\sin(q_{1})`: function arguments need no stretchy parentheses.
    let text = match crate::hand_form::latex(e) {
        Some(text) => text,
        None => round_decimals(&symdyn_expr::latex(e))
            .replace("{\\left(", "(")
            .replace(" \\right)}", ")"),
    };
    if text.len() <= MAX_ENTRY_CHARS {
        text
    } else {
        format!(
            "\\text{{(an expression of {} characters: in the generated code, counted in appendix A)}}",
            text.len()
        )
    }
}

/// Number of nodes of `e` written out as a tree, counted up to `limit`
/// (shared subexpressions counted each time they occur).
fn tree_size(e: Expr, limit: usize) -> usize {
    symdyn_expr::with_graph(|g| {
        let mut memo = std::collections::HashMap::new();
        tree_size_of(g, e.id(), limit, &mut memo)
    })
}

fn tree_size_of(
    g: &symdyn_expr::Graph,
    id: symdyn_expr::Id,
    limit: usize,
    memo: &mut std::collections::HashMap<symdyn_expr::Id, usize>,
) -> usize {
    if let Some(&n) = memo.get(&id) {
        return n;
    }
    let mut n = 1usize;
    for child in g.node(id).children() {
        if n > limit {
            break;
        }
        n = n.saturating_add(tree_size_of(g, child, limit, memo));
    }
    let n = n.min(limit + 1);
    memo.insert(id, n);
    n
}

/// Rewrites every decimal literal (digits with a point) of `latex` with
/// [`number`]; integers, subscripts and commands are left alone.
fn round_decimals(latex: &str) -> String {
    let mut out = String::with_capacity(latex.len());
    let mut chars = latex.char_indices().peekable();
    while let Some((start, c)) = chars.next() {
        // A literal starts at a digit that does not continue a name (`q1`).
        let continues_name = out
            .chars()
            .last()
            .is_some_and(|p| p.is_ascii_alphabetic() || p == '_');
        if !c.is_ascii_digit() || continues_name {
            out.push(c);
            continue;
        }
        let mut end = start + c.len_utf8();
        while let Some(&(i, d)) = chars.peek() {
            if d.is_ascii_digit() || d == '.' {
                end = i + d.len_utf8();
                chars.next();
            } else {
                break;
            }
        }
        let literal = &latex[start..end];
        // The engine writes `9.99999 \cdot 10^{-5}`: the mantissa is rounded
        // with its power, so it cannot become `10 \cdot 10^{-5}`.
        let power = latex[end..].strip_prefix(" \\cdot 10^{").and_then(|rest| {
            let close = rest.find('}')?;
            let exponent: i32 = rest[..close].parse().ok()?;
            Some((exponent, " \\cdot 10^{".len() + close + 1))
        });
        match (literal.parse::<f64>(), power) {
            (Ok(v), Some((exponent, skip))) => {
                out.push_str(&crate::hand_form::number(v * 10f64.powi(exponent)));
                for _ in 0..latex[end..end + skip].chars().count() {
                    chars.next();
                }
            }
            (Ok(v), None) if literal.contains('.') => out.push_str(&number(v)),
            _ => out.push_str(literal),
        }
    }
    out
}

/// `pmatrix` of a matrix of expressions.
pub fn matrix(m: &ExprMatrix) -> String {
    pmatrix(m.rows, m.cols, |r, c| expr(m.get(r, c)))
}

/// `pmatrix` of row-major numbers.
pub fn numbers(rows: usize, cols: usize, values: &[f64]) -> String {
    pmatrix(rows, cols, |r, c| number(values[r * cols + c]))
}

/// A `pmatrix` whose entries `entry(r, c)` gives.
pub fn pmatrix(rows: usize, cols: usize, entry: impl Fn(usize, usize) -> String) -> String {
    let body: Vec<String> = (0..rows)
        .map(|r| {
            (0..cols)
                .map(|c| entry(r, c))
                .collect::<Vec<_>>()
                .join(" & ")
        })
        .collect();
    format!(
        "\\begin{{pmatrix}} {} \\end{{pmatrix}}",
        body.join(" \\\\ ")
    )
}

/// A number with up to six significant digits and no trailing zeros
/// (`0.5697`, `44.8317`); outside 1e-4 ≤ |x| < 1e6 in short scientific
/// notation with three significant digits (`2.4e-4`, `1.38e-12`); exact
/// zero as `0`.
pub fn number(x: f64) -> String {
    if x == 0.0 {
        return "0".into();
    }
    if !x.is_finite() {
        return format!("{x}");
    }
    let magnitude = x.abs().log10().floor();
    if !(-4.0..6.0).contains(&magnitude) {
        return scientific(x, 3);
    }
    // Six significant digits: decimals = 5 - floor(log10 |x|), at least 0.
    let decimals = (5.0 - magnitude).max(0.0) as usize;
    let s = format!("{x:.decimals$}");
    let s = if s.contains('.') {
        s.trim_end_matches('0').trim_end_matches('.').to_string()
    } else {
        s
    };
    if s == "-0" { "0".into() } else { s }
}

/// `x` in scientific notation with `digits` significant digits, trailing
/// zeros dropped: `2.4e-4`, `-1e-7`, `1.23e6`.
pub fn scientific(x: f64, digits: usize) -> String {
    let text = format!("{x:.prec$e}", prec = digits.saturating_sub(1));
    match text.split_once('e') {
        Some((mantissa, exponent)) => {
            let mantissa = if mantissa.contains('.') {
                mantissa.trim_end_matches('0').trim_end_matches('.')
            } else {
                mantissa
            };
            format!("{mantissa}e{exponent}")
        }
        None => text,
    }
}

/// A measured value for the report's tables: four significant digits
/// (`0.5697`, `2.4e-4`).
pub fn measured(x: f64) -> String {
    if x == 0.0 {
        return "0".into();
    }
    if !x.is_finite() {
        return format!("{x}");
    }
    let magnitude = x.abs().log10().floor();
    if !(-3.0..5.0).contains(&magnitude) {
        return scientific(x, 2);
    }
    let decimals = (3.0 - magnitude).max(0.0) as usize;
    let s = format!("{x:.decimals$}");
    let s = if s.contains('.') {
        s.trim_end_matches('0').trim_end_matches('.').to_string()
    } else {
        s
    };
    if s == "-0" { "0".into() } else { s }
}

/// A constant angle: exact fractions of pi as `\frac{\pi}{2}`, others as numbers.
pub fn angle(a: Angle) -> String {
    match a.pi_fraction() {
        Some((0, _)) => "0".into(),
        Some((p, q)) => {
            let sign = if (p < 0) != (q < 0) { "-" } else { "" };
            let (p, q) = (p.unsigned_abs(), q.unsigned_abs());
            match (p, q) {
                (1, 1) => format!("{sign}\\pi"),
                (p, 1) => format!("{sign}{p}\\pi"),
                (1, q) => format!("{sign}\\frac{{\\pi}}{{{q}}}"),
                (p, q) => format!("{sign}\\frac{{{p}\\pi}}{{{q}}}"),
            }
        }
        None => number(a.value()),
    }
}

/// `offset + variable`, dropping a zero offset: `\frac{\pi}{2} + q_3`.
pub fn plus_variable(offset: &str, variable: &str) -> String {
    if offset == "0" {
        variable.to_string()
    } else {
        format!("{offset} + {variable}")
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn numbers_are_compact() {
        assert_eq!(number(0.0), "0");
        assert_eq!(number(1e-15), "1e-15");
        assert_eq!(number(2.4e-4), "0.00024");
        assert_eq!(number(2.4e-5), "2.4e-5");
        assert_eq!(measured(0.569705), "0.5697");
        assert_eq!(measured(2.4e-4), "2.4e-4");
        assert_eq!(measured(-0.00001), "-1e-5");
        assert_eq!(measured(123.456), "123.5");
        assert_eq!(number(0.25), "0.25");
        assert_eq!(number(4.57), "4.57");
        assert_eq!(number(-44.8317), "-44.8317");
        assert_eq!(number(1.1561869), "1.15619");
        assert_eq!(number(123456.0), "123456");
        assert_eq!(number(1234567.0), "1.23e6");
        assert_eq!(number(-0.0000001), "-1e-7");
    }

    #[test]
    fn angles_print_exact_fractions_of_pi() {
        assert_eq!(angle(Angle::pi_times(1, 2)), "\\frac{\\pi}{2}");
        assert_eq!(angle(Angle::pi_times(-1, 2)), "-\\frac{\\pi}{2}");
        assert_eq!(angle(Angle::pi_times(2, 3)), "\\frac{2\\pi}{3}");
        assert_eq!(angle(Angle::pi_times(1, 1)), "\\pi");
        assert_eq!(angle(Angle::ZERO), "0");
        assert_eq!(angle(Angle::radians(0.5)), "0.5");
        assert_eq!(plus_variable("0", "q_1"), "q_1");
        assert_eq!(
            plus_variable("\\frac{\\pi}{2}", "q_3"),
            "\\frac{\\pi}{2} + q_3"
        );
    }

    #[test]
    fn long_decimals_are_rounded_for_reading() {
        assert_eq!(
            round_decimals(
                "q_{2} + 0.44999999999999996 - 2.8370520000000004 \\sin{\\left(q_{3} \\right)}"
            ),
            "q_{2} + 0.45 - 2.83705 \\sin{\\left(q_{3} \\right)}"
        );
        assert_eq!(
            round_decimals("\\dot{q}_{12}^{2} + 3 x2"),
            "\\dot{q}_{12}^{2} + 3 x2"
        );
        assert_eq!(round_decimals("1.5 \\cdot 10^{-7}"), "1.5 \\cdot 10^{-7}");
        assert_eq!(
            round_decimals("2 q_{1} + 9.9999999999 \\cdot 10^{-5} q_{2}"),
            "2 q_{1} + 10^{-4} q_{2}"
        );
    }

    #[test]
    fn matrices_are_pmatrix() {
        assert_eq!(
            numbers(2, 2, &[1.0, 0.0, 0.0, 2.5]),
            "\\begin{pmatrix} 1 & 0 \\\\ 0 & 2.5 \\end{pmatrix}"
        );
    }
}
