//! A small document model and its two renderings: Markdown with LaTeX math
//! (`$…$` inline, `$$…$$` display, as GitHub and pandoc read it) and a
//! self-contained HTML page whose math MathJax typesets.
//!
//! The report is built as plain data ([`Block`]s) first and rendered after,
//! so both outputs always say the same thing.

use std::fmt::Write;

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

    /// A standalone HTML page; the math is typeset by MathJax when the page
    /// is opened with network access and stays readable LaTeX without.
    pub fn to_html(&self, title: &str) -> String {
        let mut out = String::new();
        let _ = write!(
            out,
            "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n\
             <title>{}</title>\n\
             <script>window.MathJax = {{ tex: {{ inlineMath: [['$', '$']], displayMath: [['$$', '$$']] }} }};</script>\n\
             <script defer src=\"https://cdn.jsdelivr.net/npm/mathjax@3/es5/tex-chtml.js\"></script>\n\
             <style>body {{ font-family: sans-serif; max-width: 70em; margin: 2em auto; padding: 0 1em; line-height: 1.45; }}\n\
             table {{ border-collapse: collapse; margin: 1em 0; }} td, th {{ border: 1px solid #bbb; padding: 0.2em 0.6em; text-align: right; }}\n\
             th {{ background: #f0f0f0; }} img {{ max-width: 100%; }} pre {{ background: #f6f6f6; padding: 0.6em; overflow-x: auto; }}\n\
             .math {{ overflow-x: auto; }}</style>\n</head>\n<body>\n",
            escape(title)
        );
        for block in &self.blocks {
            match block {
                Block::Heading { level, text } => {
                    let _ = writeln!(out, "<h{level}>{}</h{level}>", escape(text));
                }
                Block::Paragraph(text) => {
                    let _ = writeln!(out, "<p>{}</p>", escape(text));
                }
                Block::Math(latex) => {
                    let _ = writeln!(out, "<div class=\"math\">$${}$$</div>", escape(latex));
                }
                Block::Table { header, rows } => {
                    out.push_str("<table>\n<tr>");
                    for h in header {
                        let _ = write!(out, "<th>{}</th>", escape(h));
                    }
                    out.push_str("</tr>\n");
                    for row in rows {
                        out.push_str("<tr>");
                        for c in row {
                            let _ = write!(out, "<td>{}</td>", escape(c));
                        }
                        out.push_str("</tr>\n");
                    }
                    out.push_str("</table>\n");
                }
                Block::Image { path, alt } => {
                    let _ = writeln!(
                        out,
                        "<figure><img src=\"{}\" alt=\"{}\"><figcaption>{}</figcaption></figure>",
                        escape(path),
                        escape(alt),
                        escape(alt)
                    );
                }
            }
        }
        out.push_str("</body>\n</html>\n");
        out
    }
}

/// Escapes the characters HTML gives a meaning to.
fn escape(text: &str) -> String {
    let mut out = String::with_capacity(text.len());
    for c in text.chars() {
        match c {
            '&' => out.push_str("&amp;"),
            '<' => out.push_str("&lt;"),
            '>' => out.push_str("&gt;"),
            '"' => out.push_str("&quot;"),
            _ => out.push(c),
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
    fn html_escapes_text_but_keeps_math_delimiters() {
        let html = sample().to_html("T <1>");
        assert!(html.contains("<title>T &lt;1&gt;</title>"));
        assert!(html.contains("<p>The mass $m_1 &lt; m_2$ &amp; more.</p>"));
        assert!(html.contains("$$B(q) = \\begin{pmatrix} a &amp; b"));
        assert!(html.contains("<img src=\"plots/x.png\""));
        assert!(html.trim_end().ends_with("</html>"));
    }
}
