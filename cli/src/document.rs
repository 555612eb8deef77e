//! A small document model and its two renderings: Markdown with LaTeX math
//! (`$…$` inline, `$$…$$` display, as GitHub and pandoc read it) and a
//! self-contained HTML page with the math as MathML (no script, no network).
//!
//! Text is the report's own inline Markdown; a string from a user's file
//! (robot, link, joint names) goes in only through [`text`], which escapes
//! it, so it cannot open markup in either output.
//!
//! The report is built as plain data ([`Block`]s) first and rendered after,
//! so both outputs always say the same thing.

use std::fmt::Write;

use crate::html;

/// One block of a document.
#[derive(Clone, Debug, PartialEq)]
pub enum Block {
    /// A section heading; level 1 is the document title.
    Heading {
        /// 1 to 4.
        level: u8,
        /// Heading text.
        text: String,
    },
    /// Running text; may contain inline math between single `$`.
    Paragraph(String),
    /// A displayed formula (LaTeX, without the `$$`).
    Math(String),
    /// A table; cells may contain inline math.
    Table {
        /// Column headings.
        header: Vec<String>,
        /// Rows, each as long as the header.
        rows: Vec<Vec<String>>,
    },
    /// The table of contents: every level-2 and level-3 heading, linked.
    Contents,
    /// An image file, relative to the document.
    Image {
        /// Relative path of the file.
        path: String,
        /// Alternative text / caption.
        alt: String,
    },
}

/// A document: a title and its blocks.
#[derive(Clone, Debug, Default)]
pub struct Document {
    /// The blocks in reading order.
    pub blocks: Vec<Block>,
}

impl Document {
    /// Appends a heading.
    pub fn heading(&mut self, level: u8, text: impl Into<String>) {
        self.blocks.push(Block::Heading {
            level: level.clamp(1, 4),
            text: text.into(),
        });
    }

    /// Appends a paragraph.
    pub fn paragraph(&mut self, text: impl Into<String>) {
        self.blocks.push(Block::Paragraph(text.into()));
    }

    /// Appends a displayed formula.
    pub fn math(&mut self, latex: impl Into<String>) {
        self.blocks.push(Block::Math(latex.into()));
    }

    /// Appends a table.
    pub fn table(&mut self, header: Vec<String>, rows: Vec<Vec<String>>) {
        self.blocks.push(Block::Table { header, rows });
    }

    /// Appends an image.
    pub fn image(&mut self, path: impl Into<String>, alt: impl Into<String>) {
        self.blocks.push(Block::Image {
            path: path.into(),
            alt: alt.into(),
        });
    }

    /// Appends the table of contents (rendered from the headings).
    pub fn contents(&mut self) {
        self.blocks.push(Block::Contents);
    }

    /// The image paths the document refers to, in order.
    pub fn images(&self) -> impl Iterator<Item = &str> {
        self.blocks.iter().filter_map(|b| match b {
            Block::Image { path, .. } => Some(path.as_str()),
            _ => None,
        })
    }

    /// Markdown with LaTeX math.
    pub fn to_markdown(&self) -> String {
        let mut out = String::new();
        for block in &self.blocks {
            match block {
                Block::Heading { level, text } => {
                    let _ = writeln!(out, "{} {text}\n", "#".repeat(usize::from(*level)));
                }
                Block::Contents => {
                    for (level, text) in self.outline() {
                        let _ = writeln!(
                            out,
                            "{}- [{text}](#{})",
                            "  ".repeat(usize::from(level - 2)),
                            slug(&text)
                        );
                    }
                    out.push('\n');
                }
                Block::Paragraph(text) => {
                    let _ = writeln!(out, "{text}\n");
                }
                Block::Math(latex) => {
                    let _ = writeln!(out, "$$\n{latex}\n$$\n");
                }
                Block::Table { header, rows } => {
                    let cell = |c: &String| c.replace('|', "\\|");
                    let _ = writeln!(
                        out,
                        "| {} |",
                        header.iter().map(cell).collect::<Vec<_>>().join(" | ")
                    );
                    let _ = writeln!(out, "|{}", "---|".repeat(header.len()));
                    for row in rows {
                        let _ = writeln!(
                            out,
                            "| {} |",
                            row.iter().map(cell).collect::<Vec<_>>().join(" | ")
                        );
                    }
                    out.push('\n');
                }
                Block::Image { path, alt } => {
                    let _ = writeln!(out, "![{alt}]({path})\n");
                }
            }
        }
        out
    }

    /// The level-2 and level-3 headings, in order.
    fn outline(&self) -> Vec<(u8, String)> {
        self.blocks
            .iter()
            .filter_map(|b| match b {
                Block::Heading { level, text } if (2..=3).contains(level) && text != "Contents" => {
                    Some((*level, text.clone()))
                }
                _ => None,
            })
            .collect()
    }

    /// A standalone HTML page: the math as MathML, which the browser lays
    /// out itself; no script and nothing fetched. The plots are the PNG
    /// files beside it.
    pub fn to_html(&self, title: &str) -> String {
        let mut out = String::new();
        let _ = write!(
            out,
            "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n\
             <meta http-equiv=\"Content-Security-Policy\" content=\"default-src 'none'; img-src 'self' data:; style-src 'unsafe-inline'\">\n\
             <title>{}</title>\n\
             <style>body {{ font-family: serif; max-width: 60em; margin: 2em auto; padding: 0 1em; line-height: 1.45; }}\n\
             table {{ border-collapse: collapse; margin: 1em 0; }} td, th {{ border: 1px solid #bbb; padding: 0.2em 0.6em; text-align: right; }}\n\
             th {{ background: #f0f0f0; }} img {{ max-width: 100%; }} .math {{ overflow-x: auto; margin: 0.8em 0; }}\n\
             .math-error {{ color: #b00; }} nav li {{ list-style: none; }}</style>\n</head>\n<body>\n",
            html::escape(title)
        );
        for block in &self.blocks {
            match block {
                Block::Heading { level, text } => {
                    let _ = writeln!(
                        out,
                        "<h{level} id=\"{}\">{}</h{level}>",
                        slug(text),
                        html::inline(text)
                    );
                }
                Block::Contents => {
                    out.push_str("<nav><ul>\n");
                    for (level, text) in self.outline() {
                        let _ = writeln!(
                            out,
                            "<li style=\"margin-left: {}em\"><a href=\"#{}\">{}</a></li>",
                            2 * (level - 2),
                            slug(&text),
                            html::inline(&text)
                        );
                    }
                    out.push_str("</ul></nav>\n");
                }
                Block::Paragraph(text) => {
                    let _ = writeln!(out, "<p>{}</p>", html::inline(text));
                }
                Block::Math(latex) => {
                    let _ = writeln!(
                        out,
                        "<div class=\"math\">{}</div>",
                        html::formula(latex, true)
                    );
                }
                Block::Table { header, rows } => {
                    out.push_str("<table>\n<tr>");
                    for h in header {
                        let _ = write!(out, "<th>{}</th>", html::inline(h));
                    }
                    out.push_str("</tr>\n");
                    for row in rows {
                        out.push_str("<tr>");
                        for c in row {
                            let _ = write!(out, "<td>{}</td>", html::inline(c));
                        }
                        out.push_str("</tr>\n");
                    }
                    out.push_str("</table>\n");
                }
                Block::Image { path, alt } => {
                    let _ = writeln!(
                        out,
                        "<figure><img src=\"{}\" alt=\"{}\"><figcaption>{}</figcaption></figure>",
                        html::escape(path),
                        html::escape(alt),
                        html::escape(alt)
                    );
                }
            }
        }
        out.push_str("</body>\n</html>\n");
        out
    }
}

/// A heading's anchor, as GitHub and this page's HTML name it: lower case,
/// punctuation dropped, spaces as hyphens.
pub fn slug(text: &str) -> String {
    text.chars()
        .flat_map(char::to_lowercase)
        .filter_map(|c| match c {
            ' ' => Some('-'),
            c if c.is_alphanumeric() || c == '-' || c == '_' => Some(c),
            _ => None,
        })
        .collect()
}

/// A string from a user's file, escaped for the report's inline Markdown:
/// every ASCII punctuation character backslash-escaped (CommonMark's rule,
/// which the HTML rendering follows too), so a name like `<script>` or
/// `*/` is shown as written and opens nothing. `|` is left to the table
/// renderer, which escapes it in cells.
pub fn text(s: &str) -> String {
    let mut out = String::with_capacity(s.len());
    for c in s.chars() {
        if c.is_ascii_punctuation() && c != '|' {
            out.push('\\');
        }
        if c.is_control() {
            out.push(' ');
        } else {
            out.push(c);
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    fn sample() -> Document {
        let mut d = Document::default();
        d.heading(1, "Report");
        d.paragraph("The mass $m_1 < m_2$ & more.");
        d.math("B(q) = \\begin{pmatrix} a & b \\\\ b & c \\end{pmatrix}");
        d.table(
            vec!["a".into(), "b|c".into()],
            vec![vec!["1".into(), "2".into()]],
        );
        d.image("plots/x.png", "a plot");
        d
    }

    #[test]
    fn markdown_has_every_block() {
        let md = sample().to_markdown();
        assert!(md.starts_with("# Report\n"));
        assert!(md.contains("$$\nB(q) = \\begin{pmatrix}"));
        assert!(md.contains("| a | b\\|c |\n|---|---|\n| 1 | 2 |"));
        assert!(md.contains("![a plot](plots/x.png)"));
        assert_eq!(sample().images().collect::<Vec<_>>(), ["plots/x.png"]);
    }

    #[test]
    fn html_has_mathml_and_no_script() {
        let html = sample().to_html("T <1>");
        assert!(html.contains("<title>T &lt;1&gt;</title>"));
        assert!(html.contains("<p>The mass <math"), "{html}");
        assert!(html.contains("&amp; more.</p>"));
        assert!(html.contains("<div class=\"math\"><math"));
        assert!(!html.contains("<script") && !html.contains("https://"));
        assert!(!html.contains('$'), "raw TeX left: {html}");
        assert!(html.contains("<img src=\"plots/x.png\""));
        assert!(html.trim_end().ends_with("</html>"));
    }

    #[test]
    fn user_strings_cannot_inject_markup() {
        let hostile = "<script>alert('x')</script> *x* [a](javascript:b) $\\x$ `c`";
        let mut d = Document::default();
        d.heading(2, format!("1 Robot {}", text(hostile)));
        d.paragraph(format!("Link {}.", text(hostile)));
        d.table(vec!["name".into()], vec![vec![text(hostile)]]);
        let html = d.to_html(hostile);
        assert!(
            !html.contains("<script") && !html.contains("href=\"javascript"),
            "{html}"
        );
        assert!(
            !html.contains("<math") && !html.contains("<code>"),
            "{html}"
        );
        assert!(
            html.contains("&lt;script&gt;alert(&#39;x&#39;)&lt;/script&gt;"),
            "{html}"
        );
        let md = d.to_markdown();
        // Every `<` is escaped, and no link opens.
        assert!(
            !md.replace("\\<", "").contains('<') && !md.contains("](javascript"),
            "{md}"
        );
        assert!(
            md.contains("\\<script\\>") && md.contains("\\*x\\*"),
            "{md}"
        );
    }

    #[test]
    fn contents_link_every_section() {
        let mut d = Document::default();
        d.contents();
        d.heading(2, "1 Kinematics");
        d.heading(3, "1.2 Direct kinematics");
        let md = d.to_markdown();
        assert!(md.contains("- [1 Kinematics](#1-kinematics)\n  - [1.2 Direct kinematics](#12-direct-kinematics)"), "{md}");
        assert!(d.to_html("t").contains("<h3 id=\"12-direct-kinematics\">"));
    }
}
