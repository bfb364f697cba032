//! Source-located diagnostics: what went wrong in a robot file, where, and how
//! it is shown (`file:line:column`, the offending line and a mark under the
//! token, rendered by annotate-snippets).

use std::fmt;
use std::path::PathBuf;

use annotate_snippets::{AnnotationKind, Level, Origin, Renderer, Snippet};

/// How serious a diagnostic is.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Severity {
    /// The file is rejected.
    Error,
    /// The file is accepted, but something in it is suspicious.
    Warning,
}

/// One message about one place in a robot file.
#[derive(Clone, Debug, PartialEq)]
pub struct Diagnostic {
    /// Error or warning.
    pub severity: Severity,
    /// 1-based line; 0 when the position is unknown.
    pub line: u64,
    /// 1-based column; 0 when the position is unknown.
    pub column: u64,
    /// What is wrong, in words.
    pub message: String,
}

impl Diagnostic {
    /// An error at a position.
    pub fn error(line: u64, column: u64, message: impl Into<String>) -> Self {
        Self {
            severity: Severity::Error,
            line,
            column,
            message: message.into(),
        }
    }

    /// A warning at a position.
    pub fn warning(line: u64, column: u64, message: impl Into<String>) -> Self {
        Self {
            severity: Severity::Warning,
            line,
            column,
            message: message.into(),
        }
    }

    /// Renders the diagnostic against the source text it refers to, as
    /// compilers do (annotate-snippets): the message, `--> file:line:column`,
    /// the line and a mark under the offending token. Ends with a newline.
    pub fn render(&self, file: &str, source: &str) -> String {
        let level = match self.severity {
            Severity::Error => Level::ERROR,
            Severity::Warning => Level::WARNING,
        };
        let title = level.primary_title(&self.message);
        let report = match self.span(source) {
            Some(span) => [title.element(
                Snippet::source(source)
                    .path(file)
                    .annotation(AnnotationKind::Primary.span(span)),
            )],
            None => [title.element(Origin::path(file))],
        };
        Renderer::plain().render(&report) + "\n"
    }

    /// The byte range of the token at `line:column` (1-based; the column
    /// counts characters), up to the next blank or YAML delimiter; at least
    /// one character wide. `None` when the position is unknown or outside
    /// the text.
    fn span(&self, source: &str) -> Option<std::ops::Range<usize>> {
        if self.line == 0 {
            return None;
        }
        let mut start = 0;
        for _ in 1..self.line {
            start += source[start..].find('\n')? + 1;
        }
        let text = &source[start..];
        let line = &text[..text.find('\n').unwrap_or(text.len())];
        let column = usize::try_from(self.column.max(1) - 1).ok()?;
        let from = line
            .char_indices()
            .nth(column)
            .map_or(line.len(), |(i, _)| i);
        let token = line[from..]
            .find(|c: char| c.is_whitespace() || ",:[]{}#".contains(c))
            .unwrap_or(line.len() - from);
        let width = line[from..].chars().next().map_or(0, char::len_utf8);
        Some(start + from..start + from + token.max(width))
    }
}

/// A robot file that could not be read or was rejected: every error found,
/// with the file's text so that each one can be shown in place. `Display`
/// renders them in place; `Debug` is short (the path and each error's
/// position and message, not the text).
#[derive(Clone)]
pub struct LoadError {
    /// The file as given by the caller.
    pub path: PathBuf,
    /// Its text (empty when it could not be read).
    pub source_text: String,
    /// The errors (and any warnings found along the way), in file order.
    pub diagnostics: Vec<Diagnostic>,
}

impl LoadError {
    /// The errors only (no warnings).
    pub fn errors(&self) -> impl Iterator<Item = &Diagnostic> {
        self.diagnostics
            .iter()
            .filter(|d| d.severity == Severity::Error)
    }
}

impl fmt::Display for LoadError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let file = self.path.display().to_string();
        for d in &self.diagnostics {
            write!(f, "{}", d.render(&file, &self.source_text))?;
        }
        let n = self.errors().count();
        write!(
            f,
            "{file}: {n} error{} found",
            if n == 1 { "" } else { "s" }
        )
    }
}

impl fmt::Debug for LoadError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let errors: Vec<String> = self
            .errors()
            .map(|d| format!("{}:{}: {}", d.line, d.column, d.message))
            .collect();
        f.debug_struct("LoadError")
            .field("path", &self.path)
            .field("errors", &errors)
            .finish()
    }
}

impl std::error::Error for LoadError {}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn render_points_at_the_column() {
        let d = Diagnostic::error(2, 5, "bad");
        let text = d.render("x.yaml", "a: 1\nbc: 22 # note\n");
        assert!(text.starts_with("error: bad\n"), "{text}");
        assert!(text.contains("x.yaml:2:5"), "{text}");
        assert!(text.contains("2 | bc: 22 # note"), "{text}");
        // The mark covers the token at line 2, column 5: `22`, not the comment.
        let mark = text.lines().find(|l| l.contains('^')).expect("a mark");
        assert_eq!(mark.find('^'), Some("2 | bc: ".len()), "{text}");
        assert_eq!(mark.matches('^').count(), 2, "{text}");
        let unknown = Diagnostic::warning(0, 0, "cannot read").render("y.yaml", "");
        assert!(unknown.contains("--> y.yaml"), "{unknown}");
        // A position past the end of the text renders without a snippet.
        assert!(
            Diagnostic::error(9, 1, "x")
                .render("z.yaml", "a: 1\n")
                .contains("z.yaml")
        );
    }
}
