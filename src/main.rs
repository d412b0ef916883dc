//! `facetoon`: turn one neutral face into an animated artistic character.
//!
//! A thin command-line layer over `facetoon-core` and the style plugins; see the README.

mod batch;
mod commands;
mod lint;
mod photo;
mod plugin;
mod serve;

use std::path::PathBuf;
use std::process::ExitCode;

use clap::{Args, Parser, Subcommand};

/// Turn one neutral face into an animated artistic character.
#[derive(Parser, Debug)]
#[command(name = "facetoon", version, about, long_about = None)]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Subcommand, Debug)]
enum Command {
    /// Draw one face (neutral or with an expression) in a style, as SVG or PNG.
    Render(RenderArgs),
    /// Animate a face with a performer's expression sequence (APNG, GIF or a folder of frames).
    Animate(AnimateArgs),
    /// Transfer a performer's expressions onto a face and write the landmarks as JSON.
    Transfer(TransferArgs),
    /// Convert a face to another landmark scheme (and/or another file format).
    Convert {
        #[command(flatten)]
        face: FaceArgs,
        /// Target scheme: ibug68, imm58 or a scheme .ron file.
        #[arg(long, default_value = "ibug68")]
        to: String,
        /// Output file (.pts, .json, .xml, .asf with --image-size; `-`: JSON on standard output).
        #[arg(short, long)]
        output: PathBuf,
    },
    /// Build or inspect expression databases.
    #[command(subcommand)]
    Db(DbCommand),
    /// Evaluate the method on annotated faces.
    #[command(subcommand)]
    Eval(EvalCommand),
    /// Check templates, landmark schemes, style presets and plugin manifests, and report
    /// every problem like a compiler (code, file:line:column, snippet, help).
    Lint {
        /// Template folders, scheme/preset `.ron` files, plugin folders or folders of them
        /// (default: the bundled templates, style presets, plugins and schemes).
        paths: Vec<PathBuf>,
        /// `text` (reports on stderr) or `json` (one JSON array on stdout).
        #[arg(long, value_enum, default_value = "text")]
        format: lint::Format,
        /// Fail (exit 1) on warnings too.
        #[arg(long)]
        deny_warnings: bool,
    },
    /// List the builtin styles, plugin folders, presets, templates and builtin sequences, each
    /// with where it was found (see "Search path" in the README).
    #[command(
        after_help = "Examples:\n  facetoon list\n  facetoon list --options comic\n  facetoon list --options plugins/sketch"
    )]
    List {
        /// Print the options of one style (a builtin, preset or plugin folder): type, default,
        /// range and what it does.
        #[arg(long, value_name = "STYLE")]
        options: Option<String>,
    },
    /// Run many renders and animations from a JSON-lines file: in parallel, resumable, with a
    /// report of failures and `--shard I/N` for schedulers.
    Batch(batch::BatchArgs),
    /// Print a shell completion script (bash, zsh, fish, elvish, powershell) to standard output.
    #[command(
        after_help = "Example:\n  facetoon completions bash > /etc/bash_completion.d/facetoon"
    )]
    Completions {
        /// The shell.
        shell: clap_complete::Shell,
    },
    /// Print the man page (roff) to standard output.
    #[command(after_help = "Example:\n  facetoon man > facetoon.1 && man ./facetoon.1")]
    Man,
    /// Find faces in photos and write their 68 landmarks (JSON or .pts, pixel coordinates).
    Detect(photo::DetectArgs),
    /// Read a person's appearance from photos (hair length and colour, facial hair, glasses,
    /// skin, face shape) and print it as JSON.
    Describe(photo::DescribeArgs),
    /// Train the classic Active Shape Model (for `detect --method asm`).
    #[command(subcommand)]
    Asm(photo::AsmCommand),
    /// Make style plugins.
    #[command(subcommand)]
    Plugin(PluginCommand),
    /// Contact sheet of the acting: one row per style, one column per expression apex
    /// (neutral, happy, sad, surprise, anger, disgust, fear, blink), for one template.
    Sheet(SheetArgs),
}

#[derive(Subcommand, Debug)]
enum PluginCommand {
    /// Write a standalone style plugin crate (with its plugin.ron) to build with cargo.
    New {
        /// The plugin's name (lower case, e.g. halo).
        name: String,
        /// Folder to create (default: ./NAME).
        #[arg(long)]
        path: Option<PathBuf>,
    },
}

#[derive(Args, Debug)]
/// Arguments of `facetoon sheet`.
pub struct SheetArgs {
    #[command(flatten)]
    pub face: FaceArgs,
    #[command(flatten)]
    pub transfer: TransferOpts,
    /// Template name (ava, ben, cleo, dev).
    #[arg(long)]
    pub template: String,
    /// Folder of templates (default: the bundled templates/).
    #[arg(long)]
    pub templates: Option<PathBuf>,
    /// Styles (rows), comma separated: plugins or presets.
    #[arg(long, default_value = "sketch,cartoon,ink")]
    pub styles: String,
    /// Width of one cell in pixels.
    #[arg(long, default_value_t = 200)]
    pub size: u32,
    /// Cells per row (default: one row per style).
    #[arg(long)]
    pub columns: Option<usize>,
    /// Output PNG.
    #[arg(short, long)]
    pub output: PathBuf,
}

/// Where the face comes from and how to read it.
#[derive(Args, Debug, Clone)]
pub struct FaceArgs {
    /// The neutral face: a photo (.jpg, .png), .pts, .asf, dlib .xml (FILE#k picks face k) or
    /// facetoon .json (default: the bundled synthetic sample face).
    #[arg(long)]
    pub face: Option<PathBuf>,
    #[command(flatten)]
    pub photo: photo::PhotoOpts,
    /// Landmark scheme of the input files: ibug68, imm58 or a scheme .ron file
    /// (default: imm58 for .asf files, else ibug68).
    #[arg(long)]
    pub scheme: Option<String>,
    /// Image size WxH for .asf files when the image is not beside them.
    #[arg(long)]
    pub image_size: Option<String>,
    /// Accept a mirrored face (annotated on a mirrored photo, e.g. a selfie) and draw the
    /// person as seen; without it a mirrored face or sequence is an error.
    #[arg(long)]
    pub allow_mirrored: bool,
}

/// How the character is drawn.
#[derive(Args, Debug, Clone)]
pub struct DrawArgs {
    /// Style: a builtin name (sketch, cartoon, ink), a preset by name (comic, soft-pencil,
    /// sumi) or file (styles/comic.ron), or a plugin folder (plugins/sketch, ../halo).
    /// `facetoon list` shows them all; `facetoon list --options STYLE` its options.
    #[arg(long, default_value = "plugins/sketch")]
    pub style: String,
    /// Template: `auto` (most similar to the face) or a template name.
    #[arg(long, default_value = "auto")]
    pub template: String,
    /// Folder of templates (default: the bundled templates/).
    #[arg(long)]
    pub templates: Option<PathBuf>,
    /// Output width in pixels.
    #[arg(long, default_value_t = 512)]
    pub size: u32,
    /// Caricature factor (1 = none; 1.5 exaggerates the face's distinctive features).
    #[arg(long, default_value_t = 1.0)]
    pub exaggerate: f64,
    /// Blend a turned face with its mirror image before fitting the (frontal) template:
    /// 0 = never, 0.5 = fully symmetric (default: automatic, by the face's left/right balance).
    #[arg(long)]
    pub frontalise: Option<f64>,
    /// Seed of the style's randomness.
    #[arg(long, default_value_t = 1)]
    pub seed: u64,
    /// Style options as RON, e.g. '(outline_passes: 4)' for sketch (see `facetoon list
    /// --options STYLE`); they replace a preset's options.
    #[arg(long, default_value = "")]
    pub style_options: String,
    /// Print the template ranking with distances and each appearance choice with its reason.
    #[arg(long)]
    pub explain: bool,
    /// Hair of the character: a length (bald, short, medium, long) or a hair part
    /// (templates/parts/hair: bald, receding, short, spiky, medium, long_straight, long_wavy,
    /// bob, curly; default: read from a photo face, else the template's own).
    #[arg(long, value_name = "NAME")]
    pub hair: Option<String>,
    /// Facial hair of the character: none, stubble, moustache, beard or goatee (default: read
    /// from a photo face).
    #[arg(long, value_name = "NAME")]
    pub facial_hair: Option<String>,
    /// The character wears glasses (a glasses part; default: read from a photo face).
    #[arg(long, conflicts_with = "no_glasses")]
    pub glasses: bool,
    /// The character wears no glasses, whatever the photo shows.
    #[arg(long)]
    pub no_glasses: bool,
}

/// Expression transfer settings.
#[derive(Args, Debug, Clone)]
pub struct TransferOpts {
    /// Expression database (.ron from `facetoon db build`; default: the bundled synthetic one).
    #[arg(long)]
    pub db: Option<PathBuf>,
    /// PCA shape model (.ron from `facetoon db build --model-out`; default: trained from the
    /// database's shapes).
    #[arg(long)]
    pub model: Option<PathBuf>,
    /// Stage to output: neutral, direct, pca or full.
    #[arg(long, default_value = "full")]
    pub mode: String,
    /// The source's neutral frame (default: the sequence's first frame).
    #[arg(long)]
    pub source_neutral: Option<PathBuf>,
    /// Keep the source's rigid head motion instead of removing it.
    #[arg(long)]
    pub keep_head_motion: bool,
    /// Scale the transferred expressions (1 = as performed; 1.5 = livelier, for cartoons).
    #[arg(long, default_value_t = 1.0)]
    pub intensity: f64,
    #[command(flatten)]
    pub local: LocalOpts,
}

/// Settings of the local personalised adjustment (eq. 3).
#[derive(Args, Debug, Clone)]
pub struct LocalOpts {
    /// Local step: nearest example pairs per component, 1–64 (default 16).
    #[arg(long)]
    pub k: Option<usize>,
    /// Local step: weight λ ≥ 0 of the neutral-similarity term (default 100).
    #[arg(long)]
    pub lambda: Option<f64>,
}

#[derive(Args, Debug)]
struct RenderArgs {
    #[command(flatten)]
    face: FaceArgs,
    #[command(flatten)]
    draw: DrawArgs,
    #[command(flatten)]
    transfer: TransferOpts,
    /// Show a builtin expression at its apex (happy, sad, surprise, anger, disgust, fear, blink, talk).
    #[arg(long)]
    expression: Option<String>,
    /// Output file: .svg or .png (`-`: SVG on standard output).
    #[arg(short, long, default_value = "facetoon.png")]
    output: PathBuf,
    #[command(flatten)]
    live: LiveArgs,
}

/// Live preview: `--watch`, `--serve`, `--verbose`.
#[derive(Args, Debug, Clone)]
pub struct LiveArgs {
    /// Keep running: re-render whenever the template, the style preset or the face file is
    /// saved; a broken file is reported and the last good output is kept.
    #[arg(long)]
    pub watch: bool,
    /// With --watch: serve a live preview page on HOST:PORT (e.g. 127.0.0.1:8080; port 0
    /// picks a free one): the picture, the last error over it, updated on every save.
    #[arg(long, value_name = "ADDR")]
    pub serve: Option<String>,
    /// Print each render's time.
    #[arg(long)]
    pub verbose: bool,
}

impl LiveArgs {
    fn live(&self) -> commands::Live {
        commands::Live {
            watch: self.watch,
            serve: self.serve.clone(),
            verbose: self.verbose,
        }
    }
}

#[derive(Args, Debug)]
pub struct AnimateArgs {
    #[command(flatten)]
    pub face: FaceArgs,
    #[command(flatten)]
    pub draw: DrawArgs,
    #[command(flatten)]
    pub transfer: TransferOpts,
    /// Performer sequence: builtin:NAME, a folder of frames, a .txt list or a .json sequence.
    #[arg(long, default_value = "builtin:happy")]
    pub source: String,
    /// Frames per second.
    #[arg(long, default_value_t = 24.0)]
    pub fps: f64,
    /// Output: OUT.png (animated PNG), OUT.gif, or DIR/ (numbered SVG + PNG frames).
    #[arg(short, long, default_value = "facetoon.png")]
    pub output: PathBuf,
    /// Also write a contact sheet of frames.
    #[arg(long)]
    pub sheet: Option<PathBuf>,
    /// "Line boil": re-seed the style every frame so hand-drawn lines shimmer
    /// (default: one seed, no flicker).
    #[arg(long)]
    pub boil: bool,
    #[command(flatten)]
    pub live: LiveArgs,
}

#[derive(Args, Debug)]
struct TransferArgs {
    /// The target's neutral face (a photo or a landmark file).
    #[arg(long)]
    face: Option<PathBuf>,
    #[command(flatten)]
    photo: photo::PhotoOpts,
    /// Performer sequence: builtin:NAME, a folder of frames, a .txt list or a .json sequence.
    #[arg(long)]
    source: String,
    #[command(flatten)]
    opts: TransferOpts,
    /// Landmark scheme (must match the database's).
    #[arg(long)]
    scheme: Option<String>,
    /// Image size WxH for .asf files when the image is not beside them.
    #[arg(long)]
    image_size: Option<String>,
    /// Accept a mirrored face or sequence (see `render --help`).
    #[arg(long)]
    allow_mirrored: bool,
    /// Output JSON: {"scheme": ..., "frames": [[[x, y], ...], ...]} (`-`: standard output).
    #[arg(short, long)]
    output: PathBuf,
}

#[derive(Subcommand, Debug)]
enum DbCommand {
    /// Build a database from the IMM face database (--imm) or a list of pairs (--pairs).
    Build {
        /// IMM folder (NN-Tg.asf files): pairs neutral→smile and neutral→arbitrary per subject.
        #[arg(long, conflicts_with = "pairs")]
        imm: Option<PathBuf>,
        /// Text file of pairs, one per line: `person label neutral_file expression_file`.
        #[arg(long)]
        pairs: Option<PathBuf>,
        /// Subjects to leave out, e.g. 3,7-9.
        #[arg(long, default_value = "")]
        exclude_subjects: String,
        /// Scheme of the pair files (for --pairs).
        #[arg(long)]
        scheme: Option<String>,
        /// Output .ron file.
        #[arg(short, long)]
        output: PathBuf,
        /// Also train the PCA shape model on the database's shapes and save it here.
        #[arg(long)]
        model_out: Option<PathBuf>,
        /// Share of shape variance the model keeps.
        #[arg(long, default_value_t = 0.995)]
        variance: f64,
    },
    /// Summarise a database.
    Info {
        /// The database .ron file.
        db: PathBuf,
    },
}

#[derive(Subcommand, Debug)]
enum EvalCommand {
    /// Predict each target's expression from every other source's and compare with the truth.
    Transfer {
        /// The database (built with `facetoon db build --imm`).
        #[arg(long)]
        db: PathBuf,
        /// IMM folder of target persons (neutral type 1, expression type 2).
        #[arg(long)]
        targets: PathBuf,
        /// IMM folder of source persons (default: the targets).
        #[arg(long)]
        sources: Option<PathBuf>,
        /// Print JSON instead of a Markdown table.
        #[arg(long)]
        json: bool,
        #[command(flatten)]
        local: LocalOpts,
    },
}

fn main() -> ExitCode {
    let cli = Cli::parse();
    let result = match cli.command {
        Command::Render(a) => commands::render(
            &a.face,
            &a.draw,
            &a.transfer,
            a.expression.as_deref(),
            &a.output,
            &a.live.live(),
        ),
        Command::Animate(a) => commands::animate(&a),
        Command::Transfer(a) => commands::transfer(
            a.face.as_deref(),
            &a.source,
            &a.opts,
            a.scheme.as_deref(),
            a.image_size.as_deref(),
            a.allow_mirrored,
            &a.output,
            &a.photo,
        ),
        Command::Db(DbCommand::Build {
            imm,
            pairs,
            exclude_subjects,
            scheme,
            output,
            model_out,
            variance,
        }) => commands::db_build(
            imm.as_deref(),
            pairs.as_deref(),
            &exclude_subjects,
            scheme.as_deref(),
            &output,
            model_out.as_deref().map(|p| (p, variance)),
        ),
        Command::Db(DbCommand::Info { db }) => commands::db_info(&db),
        Command::Eval(EvalCommand::Transfer {
            db,
            targets,
            sources,
            json,
            local,
        }) => commands::eval_transfer(&db, &targets, sources.as_deref(), json, &local),
        Command::Convert { face, to, output } => commands::convert_face(&face, &to, &output),
        Command::Lint {
            paths,
            format,
            deny_warnings,
        } => lint::lint(&paths, format, deny_warnings),
        Command::List { options: None } => commands::list(),
        Command::List {
            options: Some(style),
        } => plugin::options(&style).and_then(|t| commands::print_out(&t)),
        Command::Batch(a) => batch::batch(&a),
        Command::Completions { shell } => {
            clap_complete::generate(
                shell,
                &mut <Cli as clap::CommandFactory>::command(),
                "facetoon",
                &mut std::io::stdout(),
            );
            Ok(())
        }
        Command::Man => clap_mangen::Man::new(<Cli as clap::CommandFactory>::command())
            .render(&mut std::io::stdout())
            .map_err(|e| facetoon_core::Error::io("standard output", e)),
        Command::Detect(a) => photo::detect(&a),
        Command::Asm(c) => photo::asm(&c),
        Command::Plugin(PluginCommand::New { name, path }) => plugin::new(&name, path.as_deref()),
        Command::Sheet(a) => commands::sheet(&a),
        Command::Describe(a) => photo::describe(&a),
    };
    match result {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("error: {}", cli_text(&e.to_string()));
            ExitCode::FAILURE
        }
    }
}

/// A library message in the command line's terms: each setting it names
/// ([`facetoon_core::error::setting`]) shown as this program's flag (`image_size` →
/// `--image-size`).
pub(crate) fn cli_text(text: &str) -> String {
    facetoon_core::error::render_settings(text, |name| format!("--{}", name.replace('_', "-")))
}
