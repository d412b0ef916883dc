//! `facetoon lint`: the front end of every check — templates (folders with `template.ron`),
//! landmark schemes and style presets (`.ron` files, told apart by their root struct), and
//! plugin manifests (`plugin.ron` / plugin folders). Diagnostics are
//! [`facetoon_core::diagnostic::Diagnostic`]s, rendered with `miette` (source snippet, span
//! marked) or printed as one JSON array (`--format json`).
//!
//! Beyond the static checks of core, templates that load are rendered: in every installed
//! style (T025: an error when one fails) and, for ibug68 templates, animated through every
//! builtin expression on their own anchors (T024: a warning naming the stroke and the
//! expression when a warp folds over).

use std::collections::BTreeSet;
use std::fmt;
use std::io::IsTerminal;
use std::path::{Path, PathBuf};

use facetoon_core::diagnostic::{self, Diagnostic, Severity, CODES};
use facetoon_core::error::{Error, Result};
use facetoon_core::pipeline::{Rig, RigSettings};
use facetoon_core::plugin::manifest::Manifest;
use facetoon_core::style::preset::StylePreset;
use facetoon_core::template::{self, Template};
use facetoon_core::{limits, ron_text, Scheme};

/// Output format of `lint`.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, clap::ValueEnum)]
pub enum Format {
    /// Compiler-style reports on stderr: `file:line:column: severity[CODE]`, the message,
    /// the source snippet with the span marked, and the help.
    #[default]
    Text,
    /// One JSON array of diagnostics on stdout (fields: code, severity, file, line, span
    /// {column, offset, length}, message, help; absent values are null).
    Json,
}

/// What `lint` was given, sorted into kinds.
#[derive(Default)]
struct Inputs {
    templates: Vec<PathBuf>,
    presets: Vec<PathBuf>,
    schemes: Vec<PathBuf>,
    manifests: Vec<PathBuf>,
}

/// The root struct name of a RON file (`Scheme`, `Plugin`, `StylePreset`...).
fn root_struct(p: &Path) -> Option<String> {
    limits::read_text(p, limits::FileKind::Scheme)
        .ok()
        .and_then(|t| ron_text::root_struct_name(&t))
}

impl Inputs {
    fn add_file(&mut self, p: &Path) {
        let file = p.file_name().and_then(|f| f.to_str()).unwrap_or("");
        if file == template::RON_FILE || file == template::SVG_FILE {
            let dir = p
                .parent()
                .map_or_else(|| PathBuf::from("."), Path::to_path_buf);
            let dir = if dir.as_os_str().is_empty() {
                PathBuf::from(".")
            } else {
                dir
            };
            if !self.templates.contains(&dir) {
                self.templates.push(dir);
            }
            return;
        }
        match root_struct(p).as_deref() {
            Some("Scheme") => self.schemes.push(p.to_path_buf()),
            Some("Plugin") => self.manifests.push(p.to_path_buf()),
            _ if file == "plugin.ron" => self.manifests.push(p.to_path_buf()),
            _ => self.presets.push(p.to_path_buf()),
        }
    }

    fn add(&mut self, p: &Path) -> Result<()> {
        if p.is_file() {
            self.add_file(p);
        } else if p.join(template::RON_FILE).exists() {
            self.templates.push(p.to_path_buf());
        } else if p.join("plugin.ron").exists() {
            self.manifests.push(p.join("plugin.ron"));
        } else {
            let rd = std::fs::read_dir(p).map_err(|e| Error::io(p, e))?;
            let mut sub: Vec<PathBuf> = rd.filter_map(|e| e.ok().map(|e| e.path())).collect();
            sub.sort();
            for s in sub {
                if s.join(template::RON_FILE).exists() {
                    self.templates.push(s);
                } else if s.join("plugin.ron").is_file() {
                    self.manifests.push(s.join("plugin.ron"));
                } else if s.is_file() && s.extension().is_some_and(|e| e == "ron") {
                    self.add_file(&s);
                }
            }
            // Part libraries: <p>/parts/<kind>/<name>/ (or p itself is a parts folder).
            let parts = facetoon_core::compose::part_dirs(&facetoon_core::compose::parts_root(p));
            self.templates.extend(parts);
            self.templates.extend(facetoon_core::compose::part_dirs(p));
        }
        Ok(())
    }
}

/// The default paths: the user's template and style folders along the search path (else the
/// bundled ones), the plugin folders and the bundled schemes.
pub fn default_paths() -> Vec<PathBuf> {
    use facetoon_core::assets::{self, Kind, Origin};
    let mut v = Vec::new();
    for kind in [Kind::Templates, Kind::Styles] {
        let all = assets::roots(kind, None);
        let mine: Vec<PathBuf> = all
            .iter()
            .filter(|r| r.origin != Origin::Bundled)
            .map(|r| r.dir.clone())
            .collect();
        if mine.is_empty() {
            v.extend(all.into_iter().map(|r| r.dir));
        } else {
            v.extend(mine);
        }
    }
    v.push(facetoon_core::plugin::default_root());
    v.push(assets::bundled_schemes());
    v
}

/// `facetoon lint [PATHS] [--format text|json] [--deny-warnings]`. Exits with an error when
/// there are errors, or warnings with `deny_warnings`; notes never fail.
pub fn lint(paths: &[PathBuf], format: Format, deny_warnings: bool) -> Result<()> {
    let roots = if paths.is_empty() {
        default_paths()
    } else {
        paths.to_vec()
    };
    let mut inputs = Inputs::default();
    for r in &roots {
        inputs.add(r)?;
    }
    let mut diags: Vec<Diagnostic> = Vec::new();
    for d in &inputs.templates {
        let found = template::lint(d);
        let clean = !found.iter().any(Diagnostic::is_error);
        diags.extend(found);
        if clean {
            if let Ok(t) = Template::load(d) {
                diags.extend(render_checks(&t));
            }
        }
    }
    diags.extend(inputs.presets.iter().flat_map(|p| lint_preset(p)));
    diags.extend(
        inputs
            .schemes
            .iter()
            .flat_map(|p| facetoon_core::scheme::lint(p)),
    );
    diags.extend(inputs.manifests.iter().flat_map(|p| lint_manifest(p)));
    // Each file is read and indexed once, however many diagnostics it has.
    let mut texts: std::collections::HashMap<PathBuf, Option<(String, Vec<usize>)>> =
        std::collections::HashMap::new();
    for d in &mut diags {
        if d.line.is_none() || d.span.is_some() {
            continue;
        }
        let entry = texts.entry(d.file.clone()).or_insert_with(|| {
            std::fs::read_to_string(&d.file).ok().map(|t| {
                let starts = diagnostic::line_starts(&t);
                (t, starts)
            })
        });
        if let Some((text, starts)) = entry {
            d.locate_indexed(text, starts);
        }
    }
    diagnostic::sort(&mut diags);
    let count = |s: Severity| diags.iter().filter(|d| d.severity == s).count();
    let (errors, warnings, notes) = (
        count(Severity::Error),
        count(Severity::Warning),
        count(Severity::Note),
    );
    match format {
        Format::Text => {
            let text = crate::cli_text(&render_text(&diags));
            eprint!("{text}");
        }
        Format::Json => {
            let json = serde_json::to_string_pretty(&diags)
                .map_err(|e| Error::invalid_no_hint(format!("cannot write JSON: {e}")))?;
            print_out(&format!("{json}\n"))?;
        }
    }
    eprintln!(
        "linted {} templates, {} style presets, {} schemes and {} plugin manifests: {errors} errors, {warnings} warnings, {notes} notes",
        inputs.templates.len(),
        inputs.presets.len(),
        inputs.schemes.len(),
        inputs.manifests.len(),
    );
    if errors > 0 {
        return Err(Error::invalid(
            format!("{errors} lint errors"),
            "fix the problems listed above",
        ));
    }
    if deny_warnings && warnings > 0 {
        return Err(Error::invalid(
            format!("{warnings} lint warnings (--deny-warnings)"),
            "fix the problems listed above",
        ));
    }
    Ok(())
}

/// How many diagnostics the text report shows with their source snippet.
const SNIPPETS: usize = 200;

/// The text report of every diagnostic (miette's graphical handler; colours on a terminal).
pub fn render_text(diags: &[Diagnostic]) -> String {
    let theme = if std::io::stderr().is_terminal() && std::env::var_os("NO_COLOR").is_none() {
        miette::GraphicalTheme::unicode()
    } else {
        miette::GraphicalTheme::unicode_nocolor()
    };
    let handler = miette::GraphicalReportHandler::new_themed(theme)
        .with_wrap_lines(false)
        .with_links(false);
    let mut out = String::new();
    for (i, d) in diags.iter().enumerate() {
        // Past the first SNIPPETS, the short form (the file is not re-read and re-scanned for
        // each of thousands of diagnostics: the report stays linear in the input).
        if i >= SNIPPETS {
            out += &format!("{d}\n");
            continue;
        }
        let shown = Shown::new(d);
        if handler.render_report(&mut out, &shown).is_err() {
            out += &format!("{d}\n");
        }
        out.push('\n');
    }
    out
}

/// A diagnostic with its file's text, as miette sees it.
struct Shown<'a> {
    d: &'a Diagnostic,
    header: String,
    source: Option<miette::NamedSource<String>>,
}

impl<'a> Shown<'a> {
    fn new(d: &'a Diagnostic) -> Shown<'a> {
        let source = d.span.and_then(|sp| {
            let text = std::fs::read_to_string(&d.file).ok()?;
            (sp.offset + sp.length <= text.len())
                .then(|| miette::NamedSource::new(d.file.display().to_string(), text))
        });
        Shown {
            d,
            header: format!("{}: {}[{}]", d.location(), d.severity, d.code),
            source,
        }
    }
}

impl fmt::Display for Shown<'_> {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&self.d.message)
    }
}

impl fmt::Debug for Shown<'_> {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{}", self.d)
    }
}

impl std::error::Error for Shown<'_> {}

impl miette::Diagnostic for Shown<'_> {
    fn code<'b>(&'b self) -> Option<Box<dyn fmt::Display + 'b>> {
        Some(Box::new(&self.header))
    }
    fn severity(&self) -> Option<miette::Severity> {
        Some(match self.d.severity {
            Severity::Error => miette::Severity::Error,
            Severity::Warning => miette::Severity::Warning,
            Severity::Note => miette::Severity::Advice,
        })
    }
    fn help<'b>(&'b self) -> Option<Box<dyn fmt::Display + 'b>> {
        self.d
            .help
            .as_ref()
            .map(|h| Box::new(h) as Box<dyn fmt::Display>)
    }
    fn source_code(&self) -> Option<&dyn miette::SourceCode> {
        self.source.as_ref().map(|s| s as &dyn miette::SourceCode)
    }
    fn labels(&self) -> Option<Box<dyn Iterator<Item = miette::LabeledSpan> + '_>> {
        let sp = self.d.span?;
        self.source.as_ref()?;
        let title = CODES
            .iter()
            .find(|(c, _, _)| *c == self.d.code)
            .map(|(_, _, t)| t.to_string());
        Some(Box::new(std::iter::once(miette::LabeledSpan::new(
            title, sp.offset, sp.length,
        ))))
    }
}

/// The line of the `strokes` entry `"id":` in template.ron text (first one outside a comment).
fn stroke_line(text: &str, id: &str) -> Option<usize> {
    let quoted = format!("\"{id}\"");
    let start = text.find("strokes").unwrap_or(0);
    text[start..]
        .match_indices(&quoted)
        .map(|(i, _)| start + i)
        .find(|&i| {
            let line_start = text[..i].rfind('\n').map_or(0, |k| k + 1);
            text[i + quoted.len()..].trim_start().starts_with(':')
                && !text[line_start..i].contains("//")
        })
        .map(|i| text[..i].matches('\n').count() + 1)
}

/// T025 (render in every installed style) and T024 (folds under builtin expressions) for a
/// template that loads: the template is fitted to its own anchors (the character as drawn).
fn render_checks(t: &Template) -> Vec<Diagnostic> {
    let ron = t.dir.join(template::RON_FILE);
    let mut out = Vec::new();
    let scheme = match template_scheme(t) {
        Some(s) => s,
        None => return out,
    };
    let settings = RigSettings {
        width: 256.0,
        ..RigSettings::default()
    };
    let rig = match Rig::new(t, &scheme, &t.anchors, &settings) {
        Ok(r) => r,
        Err(e) => {
            out.push(
                Diagnostic::error(
                    "T025",
                    &ron,
                    format!("the template cannot be fitted to its own anchors: {e}"),
                )
                .with_help("check the anchors (they must form a face the TPS can warp)"),
            );
            return out;
        }
    };
    let strokes = rig.neutral_strokes();
    for (name, style) in installed_styles() {
        if let Err(e) = rig.render(style.as_ref(), &strokes, 0, 1, "") {
            out.push(
                Diagnostic::error(
                    "T025",
                    &ron,
                    format!("the template fails to render in the style `{name}`: {e}"),
                )
                .with_help("draw with `facetoon render --style NAME` to see it; fix the strokes the style names"),
            );
        }
    }
    out.extend(fold_checks(t, &scheme, &rig));
    out
}

/// The template's scheme: builtin, or a file in its folder.
fn template_scheme(t: &Template) -> Option<Scheme> {
    if Scheme::BUILTIN.contains(&t.scheme.as_str()) {
        Scheme::builtin(&t.scheme).ok()
    } else {
        Scheme::load(&t.dir.join(&t.scheme)).ok()
    }
}

/// Every style this program can draw with: its builtins and the plugin folders that load.
fn installed_styles() -> Vec<(String, Box<dyn facetoon_core::style::Style>)> {
    let reg = crate::plugin::registry();
    let mut out: Vec<(String, Box<dyn facetoon_core::style::Style>)> = reg
        .builtin_names()
        .into_iter()
        .filter_map(|n| reg.builtin(&n).map(|s| (n, s)))
        .collect();
    let names: BTreeSet<String> = out.iter().map(|(n, _)| n.clone()).collect();
    for m in facetoon_core::plugin::scan(&facetoon_core::plugin::default_root())
        .into_iter()
        .flatten()
    {
        if names.contains(&m.name) {
            continue;
        }
        if let Ok((s, _)) = reg.from_manifest(&m) {
            out.push((m.name.clone(), s));
        }
    }
    out
}

/// T024: for an ibug68 template, every builtin expression transferred onto its own anchors;
/// a component whose warp folds (Jacobian determinant ≤ 0) in some frame is reported once per
/// expression, naming the strokes of that component.
fn fold_checks(t: &Template, scheme: &Scheme, rig: &Rig) -> Vec<Diagnostic> {
    use facetoon_core::database::ExpressionDb;
    use facetoon_core::population;
    use facetoon_core::shape_model::ShapeModel;
    use facetoon_core::transfer::{Params, Transfer};
    if scheme.name != "ibug68" {
        return Vec::new();
    }
    let db = ExpressionDb::from_population(population::default_population());
    let Ok(model) = ShapeModel::train(&db.training_shapes(), 0.995) else {
        return Vec::new();
    };
    let ron = t.dir.join(template::RON_FILE);
    let text = std::fs::read_to_string(&ron).unwrap_or_default();
    let mut out = Vec::new();
    for name in population::BUILTIN_SEQUENCES {
        let Ok(seq) = population::builtin_sequence(name) else {
            continue;
        };
        let Ok(tr) = Transfer::new(scheme, &model, &db, &t.anchors, &seq[0], &Params::default())
        else {
            continue;
        };
        let Ok(frames) = tr.sequence(&seq) else {
            continue;
        };
        let mut folded = BTreeSet::new();
        for (k, f) in frames.iter().enumerate() {
            let Ok(report) = rig.fold_report(f) else {
                continue;
            };
            for (c, det) in report {
                if det <= 0.0 && folded.insert(c) {
                    let ids: Vec<&str> = t
                        .strokes
                        .iter()
                        .filter(|s| s.part.component() == Some(c))
                        .map(|s| s.id.as_str())
                        .collect();
                    let Some(first) = ids.first() else { continue };
                    out.push(
                        Diagnostic::warning(
                            "T024",
                            &ron,
                            format!(
                                "stroke `{first}` folds over in the builtin expression `{name}` (frame {k}: the `{c}` warp's Jacobian determinant is {det:.3}; strokes of `{c}`: {})",
                                ids.join(", ")
                            ),
                        )
                        .at_line(stroke_line(&text, first))
                        .with_help(format!("preview it with `facetoon animate --template {} --expression builtin:{name}`; give `{c}` a larger β (betas: {{ {c}: ... }}) or move its anchors apart", t.dir.display())),
                    );
                }
            }
        }
    }
    out
}

/// Problems of one plugin manifest (M001), with its line.
fn lint_manifest(path: &Path) -> Vec<Diagnostic> {
    let dir = path.parent().unwrap_or(Path::new("."));
    match Manifest::load(dir) {
        Ok(_) => Vec::new(),
        Err(e) => vec![diagnostic::from_error("M001", path, e)],
    }
}

/// Problems of one style preset: syntax and fields (P001), the plugin (P002), and whether the
/// plugin accepts the options (P003: it renders a test face with them).
fn lint_preset(path: &Path) -> Vec<Diagnostic> {
    let p = match StylePreset::load(path) {
        Ok(p) => p,
        Err(e) => return vec![diagnostic::from_error("P001", path, e)],
    };
    let style = match crate::plugin::registry().preset_plugin(&p) {
        Ok((s, _, _)) => s,
        Err(e @ Error::Parse { .. }) => return vec![diagnostic::from_error("P002", path, e)],
        Err(e) => {
            return vec![Diagnostic::error("P002", path, e.to_string()).at_line(p.plugin_line)]
        }
    };
    let declared = crate::plugin::lint_preset_options(&p);
    if !declared.is_empty() {
        return declared;
    }
    let strokes = facetoon_core::brush::fixtures::face(256.0);
    let palette = facetoon_core::style::Palette::default();
    let input = facetoon_core::style::StyleInput {
        strokes: &strokes,
        width: 256.0,
        height: 256.0,
        face_scale: facetoon_core::brush::fixtures::FACE_SCALE_512 / 2.0,
        palette: &palette,
        seed: 1,
        frame: 0,
        options: &p.options,
    };
    match style.render(&input) {
        Ok(_) => Vec::new(),
        Err(e) => vec![Diagnostic::error(
            "P003",
            path,
            format!("the {} plugin rejects these options: {e}", p.plugin),
        )
        .at_line(p.options_line)
        .with_help(format!(
            "see the parameters of the plugin `{}` (facetoon list)",
            p.plugin
        ))],
    }
}

/// Writes to stdout; a closed pipe is not an error.
fn print_out(text: &str) -> Result<()> {
    use std::io::Write;
    match std::io::stdout().lock().write_all(text.as_bytes()) {
        Err(e) if e.kind() != std::io::ErrorKind::BrokenPipe => Err(Error::io("<stdout>", e)),
        _ => Ok(()),
    }
}
