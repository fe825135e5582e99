//! The stepped-panel shell: what every panel that steps through one algorithm's trace shares.
//!
//! A panel names its algorithm ([`Algorithm`]: input, run, trace, error text), keeps a
//! [`Shell`] (player, the memoised run keyed by its input, the canvas texture, where the canvas
//! was shown, a step asked for during the frame) and fills two regions, the controls and the
//! canvas ([`SteppedPanel`]). [`Panel`] then comes from a blanket impl: the shared layout, the
//! trace views, the tables, the player, the export.

use super::{Env, Panel, PanelId, Region, layout};
use crate::canvas::{CanvasTexture, View};
use crate::widgets::player::Player;
use cg_core::{Lang, Trace};
use serde::{Deserialize, Serialize};
use std::sync::Arc;

/// One algorithm of the core as a panel runs it.
pub trait Algorithm {
    /// What the algorithm reads; a new value recomputes the run.
    type Input: Clone + PartialEq;
    /// The typed result of one run.
    type Run;
    /// Why an input is refused.
    type Error;
    /// Runs the algorithm.
    fn run(input: &Self::Input) -> Result<Self::Run, Self::Error>;
    /// The trace inside a run.
    fn trace(run: &Self::Run) -> &Trace;
    /// The error in `lang`, one line.
    fn error_text(error: &Self::Error, lang: Lang) -> String;
}

/// The run of an algorithm for the input it was last computed for.
pub struct Memo<A: Algorithm> {
    run: Option<Result<Arc<A::Run>, A::Error>>,
    run_for: Option<A::Input>,
}

impl<A: Algorithm> Default for Memo<A> {
    fn default() -> Self {
        Self {
            run: None,
            run_for: None,
        }
    }
}

impl<A: Algorithm> Memo<A> {
    /// Recomputes the run when `input` differs from the last one; true when it did.
    pub fn refresh(&mut self, input: &A::Input) -> bool {
        if self.run_for.as_ref() == Some(input) {
            return false;
        }
        self.run = Some(A::run(input).map(Arc::new));
        self.run_for = Some(input.clone());
        true
    }

    /// Forgets the run (the input cannot be run at all, e.g. an open polygon).
    pub fn clear(&mut self) {
        self.run = None;
        self.run_for = None;
    }

    /// The run, if the input was valid.
    pub fn ok(&self) -> Option<&A::Run> {
        self.run
            .as_ref()
            .and_then(|r| r.as_ref().ok())
            .map(|r| &**r)
    }

    /// A shared handle to the run, if the input was valid.
    pub fn ok_arc(&self) -> Option<Arc<A::Run>> {
        self.run.as_ref().and_then(|r| r.as_ref().ok()).cloned()
    }

    /// Why the input was refused.
    pub fn err(&self) -> Option<&A::Error> {
        self.run.as_ref().and_then(|r| r.as_ref().err())
    }

    /// The run or the refusal, if computed.
    pub fn result(&self) -> Option<&Result<Arc<A::Run>, A::Error>> {
        self.run.as_ref()
    }
}

/// Where a canvas was last shown: its screen rectangle, the model-to-pixmap view and the pixels
/// per point, so that pointer positions and model points convert both ways.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct CanvasView {
    /// The canvas on screen (points).
    pub rect: egui::Rect,
    /// Model ↔ pixmap pixels.
    pub view: View,
    /// Pixmap pixels per point.
    pub ppp: f32,
}

impl CanvasView {
    /// Takes `rect` for a canvas that is clicked and dragged: its response, the pixels per point
    /// and its size in pixels.
    pub fn allocate(ui: &mut egui::Ui, rect: egui::Rect) -> (egui::Response, f32, [f32; 2]) {
        let response = ui.allocate_rect(rect, egui::Sense::click_and_drag());
        let ppp = ui.ctx().pixels_per_point();
        (response, ppp, [rect.width() * ppp, rect.height() * ppp])
    }

    /// A model point on screen.
    pub fn ui_from_model(&self, p_model: [f64; 2]) -> egui::Pos2 {
        let px = self.view.to_px(p_model);
        egui::pos2(
            self.rect.min.x + px[0] / self.ppp,
            self.rect.min.y + px[1] / self.ppp,
        )
    }

    /// A screen point in model coordinates.
    pub fn model_from_ui(&self, p_ui: egui::Pos2) -> [f64; 2] {
        self.view.from_px([
            (p_ui.x - self.rect.min.x) * self.ppp,
            (p_ui.y - self.rect.min.y) * self.ppp,
        ])
    }
}

/// The state every stepped panel shares. Only the player is saved.
#[derive(Serialize, Deserialize)]
#[serde(default)]
pub struct Shell<A: Algorithm> {
    /// The step shown.
    pub player: Player,
    /// The run for the current input.
    #[serde(skip)]
    pub memo: Memo<A>,
    /// The canvas texture.
    #[serde(skip)]
    pub canvas: CanvasTexture,
    /// A step to show once the frame's layout is done.
    #[serde(skip)]
    pub pending_step: Option<usize>,
    /// Where the canvas was last shown.
    #[serde(skip)]
    pub last_view: Option<CanvasView>,
    /// Practising: the task, the student's cells and the progress.
    pub practice: super::practice::Practice,
}

impl<A: Algorithm> Default for Shell<A> {
    fn default() -> Self {
        Self {
            player: Player::default(),
            memo: Memo::default(),
            canvas: CanvasTexture::default(),
            pending_step: None,
            last_view: None,
            practice: super::practice::Practice::default(),
        }
    }
}

impl<A: Algorithm> Shell<A> {
    /// The run, if the input was valid.
    pub fn run(&self) -> Option<&A::Run> {
        self.memo.ok()
    }

    /// The last step of the current run, if there is one: what an edit on the canvas shows.
    pub fn last_step(&self) -> Option<usize> {
        self.run()
            .map(|r| A::trace(r).steps.len().saturating_sub(1))
    }

    /// What a canvas draws at `step`: the run, whether `step` is its last step, and an id of
    /// the run for the canvas key (a new input's run may arrive a frame after the input).
    pub fn drawn(&self, step: usize) -> (Option<Arc<A::Run>>, bool, Option<usize>) {
        let run = self.memo.ok_arc();
        let last = self.last_step().unwrap_or(0);
        let id = run.as_ref().map(|r| Arc::as_ptr(r) as usize);
        (run, step >= last, id)
    }

    /// After an edit on the canvas: the run for `input`, shown at its last step.
    pub fn show_outcome(&mut self, input: &A::Input) {
        self.memo.refresh(input);
        self.pending_step = self.last_step();
    }

    /// A model point on screen as last shown (for tests and tooltips).
    pub fn screen_of(&self, p_model: [f64; 2]) -> Option<egui::Pos2> {
        self.last_view.map(|v| v.ui_from_model(p_model))
    }
}

/// A panel that steps through the trace of one [`Algorithm`].
pub trait SteppedPanel {
    /// The algorithm.
    type Algo: Algorithm;
    /// Which panel this is.
    const ID: PanelId;
    /// The prefix of the panel's egui ids.
    const SALT: &'static str;
    /// The shared state.
    fn shell(&self) -> &Shell<Self::Algo>;
    /// The shared state, mutable.
    fn shell_mut(&mut self) -> &mut Shell<Self::Algo>;
    /// The input to run, or why there is none to run yet (shown instead of a trace).
    fn input(&self, lang: Lang) -> Result<<Self::Algo as Algorithm>::Input, String>;
    /// Called before the run is refreshed (a panel that derives state from its inputs).
    fn before_run(&mut self) {}
    /// Called after the run was refreshed (`recomputed`: the input had changed).
    fn after_run(&mut self, _recomputed: bool) {}
    /// Fills the controls region.
    fn controls_ui(&mut self, ui: &mut egui::Ui, env: Env);
    /// Fills the canvas region for `step`.
    fn canvas_ui(&mut self, ui: &mut egui::Ui, step: usize, env: Env);
    /// Sets the panel's input to a practice task's (the `input` of the task's trace);
    /// `false` when the panel cannot take it.
    fn load_task(&mut self, _input: &serde_json::Value) -> bool {
        false
    }
    /// The panel's settings in force that a new practice task is computed and checked with.
    fn task_rules(&self) -> Vec<super::practice::Rule> {
        Vec::new()
    }
    /// The exam topic the panel practises now (a panel of several topics: the one of its mode,
    /// or of the task set).
    fn topic(&self) -> Option<cg_core::trainer::Topic> {
        super::practice::topic_of(Self::ID)
    }

    /// Refreshes the run for the current input; the reason when there is nothing to run.
    fn refresh(&mut self, lang: Lang) -> Result<(), String> {
        self.before_run();
        let input = self.input(lang);
        let shell = self.shell_mut();
        let (out, recomputed) = match input {
            Ok(i) => (Ok(()), shell.memo.refresh(&i)),
            Err(why) => {
                shell.memo.clear();
                (Err(why), false)
            }
        };
        self.after_run(recomputed);
        out
    }
}

impl<P: SteppedPanel> Panel for P {
    fn id(&self) -> PanelId {
        P::ID
    }

    fn trace(&self) -> Option<&Trace> {
        self.shell().run().map(P::Algo::trace)
    }

    fn player(&mut self) -> &mut Player {
        &mut self.shell_mut().player
    }

    fn ui(&mut self, ui: &mut egui::Ui, env: Env) {
        stepped_ui(self, ui, env);
    }

    fn canvas_png(&self) -> Option<&[u8]> {
        self.shell().canvas.last_png()
    }

    fn practising(&self) -> bool {
        self.shell().practice.on
    }
}

/// The `ui` every stepped panel shares: the layout for the current run, then the step the panel
/// asked for (a new input starts at step 0, a drag shows its own step).
fn stepped_ui<P: SteppedPanel>(panel: &mut P, ui: &mut egui::Ui, env: Env) {
    if let Some(topic) = panel.topic() {
        let rules = panel.task_rules();
        let load = super::practice::frame_ui(
            ui,
            P::SALT,
            topic,
            env.lang,
            &mut panel.shell_mut().practice,
            &rules,
        );
        if let Some(input) = load
            && !panel.load_task(&input)
        {
            panel.shell_mut().practice.refuse_unshowable(env.lang);
        }
    }
    // While practising, the player and the pseudocode reach as far as the student has solved.
    let partial = if panel.shell().practice.reveals() {
        None
    } else {
        panel.shell_mut().practice.visible_trace(env.lang)
    };
    let not_ready = panel.refresh(env.lang).err();
    let run = panel.shell().memo.result().map(|r| match r {
        Ok(r) => Ok(Arc::clone(r)),
        Err(e) => Err(P::Algo::error_text(e, env.lang)),
    });
    let (trace, error) = match (&run, &not_ready) {
        (_, Some(why)) => (None, Some(why.as_str())),
        (Some(Ok(_)), None) if partial.is_some() => (partial.as_deref(), None),
        (Some(Ok(r)), None) => (Some(P::Algo::trace(r)), None),
        (Some(Err(e)), None) => (None, Some(e.as_str())),
        (None, None) => (None, None),
    };
    let mut player = std::mem::take(&mut panel.shell_mut().player);
    layout(
        ui,
        P::SALT,
        trace,
        error,
        &mut player,
        env,
        |region, ui| match region {
            Region::Controls => panel.controls_ui(ui, env),
            Region::Canvas(step) => panel.canvas_ui(ui, step, env),
        },
    );
    let shell = panel.shell_mut();
    if let Some(s) = shell.pending_step.take() {
        player.step = s;
        player.playing = false;
        ui.ctx().request_repaint();
    }
    shell.player = player;
}

/// Declares a unit struct that runs one core algorithm as an [`Algorithm`]: its input, run and
/// error types and the core function. Every run keeps its trace in a field `trace`; every core
/// error reads in a language through its `Explain::message`.
macro_rules! algorithm {
    (
        $(#[$doc:meta])*
        $name:ident: $input:ty => $run:ty, $error:ty;
        run: $f:path $(;)?
    ) => {
        $(#[$doc])*
        pub struct $name;

        impl $crate::panels::shell::Algorithm for $name {
            type Input = $input;
            type Run = $run;
            type Error = $error;
            fn run(input: &$input) -> Result<$run, $error> {
                $f(input)
            }
            fn trace(run: &$run) -> &cg_core::Trace {
                &run.trace
            }
            fn error_text(error: &$error, lang: cg_core::Lang) -> String {
                cg_core::Explain::message(error).render(lang)
            }
        }
    };
}
pub(crate) use algorithm;

/// Declares the algorithm of a panel that runs one of several core functions, by its mode: the
/// task enum (one variant per function, holding its input), the typed results, the run (the
/// trace and the result) and the errors (each reads through its own `Explain::message`), and the
/// [`Algorithm`] over them. With `, mode Name` after the error type it also declares the mode
/// enum the student picks from, a variant per function under the same name (the first is the
/// default), documented by the doc comments written above each function's line, and its
/// `CHOICES`: each mode with the English and German name written after the variant.
///
/// ```ignore
/// algorithms! {
///     /// doc
///     OpticsAlgo: OpticsTask => OpticsRun(OpticsOut), OpticsError, mode OpticsMode {
///         /// Refraction at an interface.
///         Snell ("Refraction", "Brechung"), (SnellInput) => Snell, SnellError: optics::snell;
///         /// The thin lens.
///         Lens ("Thin lens", "Dünne Linse"), (LensInput) => Lens, LensError: optics::lens;
///     }
/// }
/// ```
macro_rules! algorithms {
    (
        $(#[$doc:meta])*
        $algo:ident: $task:ident => $run:ident($out:ident), $err:ident, mode $mode:ident {
            $(#[$first_doc:meta])*
            $first:ident $first_names:expr,
                ($first_input:ty) => $first_result:ty, $first_error:ty: $first_f:path;
            $(
                $(#[$variant_doc:meta])*
                $variant:ident $names:expr,
                    ($input:ty) => $result:ty, $error:ty: $f:path;
            )*
        }
    ) => {
        /// What the panel computes: one mode per core function, the first by default.
        #[derive(
            Debug, Clone, Copy, PartialEq, Eq, Default, serde::Serialize, serde::Deserialize,
        )]
        pub enum $mode {
            $(#[$first_doc])*
            #[default]
            $first,
            $(
                $(#[$variant_doc])*
                $variant,
            )*
        }

        impl $mode {
            /// Every mode with its English and German name, as the mode radios offer them.
            pub const CHOICES: &'static [($mode, (&'static str, &'static str))] =
                &[($mode::$first, $first_names) $(, ($mode::$variant, $names))*];
        }

        $crate::panels::shell::algorithms! {
            $(#[$doc])*
            $algo: $task => $run($out), $err {
                $first($first_input) => $first_result, $first_error: $first_f;
                $($variant($input) => $result, $error: $f;)*
            }
        }
    };
    (
        $(#[$doc:meta])*
        $algo:ident: $task:ident => $run:ident($out:ident), $err:ident {
            $($variant:ident($input:ty) => $result:ty, $error:ty: $f:path;)+
        }
    ) => {
        /// One computation of the panel: the core function of its mode, with its input.
        // One task exists at a time; on wasm32 (4-byte pointers) the inputs' sizes differ more.
        #[allow(clippy::large_enum_variant)]
        #[derive(Debug, Clone, PartialEq)]
        pub enum $task {
            $(
                #[doc = concat!("`", stringify!($f), "`.")]
                $variant($input),
            )+
        }

        /// What a computation gave.
        pub enum $out {
            $(
                #[doc = concat!("The result of `", stringify!($f), "`.")]
                $variant($result),
            )+
        }

        /// A run of the panel: the trace and the typed result.
        pub struct $run {
            /// The trace of the computation.
            pub trace: cg_core::Trace,
            /// The typed result.
            pub out: $out,
        }

        /// Why a computation is refused.
        #[derive(Debug, Clone)]
        pub enum $err {
            $(
                #[doc = concat!("The reason of `", stringify!($f), "`.")]
                $variant($error),
            )+
        }

        impl cg_core::Explain for $err {
            /// The reason as a message.
            fn message(&self) -> cg_core::Message {
                match self {
                    $($err::$variant(e) => cg_core::Explain::message(e),)+
                }
            }
        }

        fn run_task(task: &$task) -> Result<$run, $err> {
            match task {
                $(
                    $task::$variant(input) => {
                        let r = $f(input).map_err($err::$variant)?;
                        Ok($run {
                            trace: r.trace.clone(),
                            out: $out::$variant(r),
                        })
                    }
                )+
            }
        }

        $crate::panels::shell::algorithm! {
            $(#[$doc])*
            $algo: $task => $run, $err;
            run: run_task
        }
    };
}
pub(crate) use algorithms;

/// Inside `impl SteppedPanel`: `shell_regions!(Panel, Algo, PanelIdVariant, "salt")` declares
/// the algorithm, the panel's id and salt, the accessors of its [`Shell`] field `shell`, and the
/// two regions handed to the panel's own `controls_ui(ui, lang)` and `canvas_ui(ui, step, lang)`
/// (or the two methods named after the salt); `shell_regions!(access Algo, Id, "salt")` leaves
/// out the regions, for a panel that writes them itself.
macro_rules! shell_regions {
    (access $algo:ty, $id:ident, $salt:literal) => {
        type Algo = $algo;
        const ID: $crate::panels::PanelId = $crate::panels::PanelId::$id;
        const SALT: &'static str = $salt;
        fn shell(&self) -> &$crate::panels::shell::Shell<$algo> {
            &self.shell
        }
        fn shell_mut(&mut self) -> &mut $crate::panels::shell::Shell<$algo> {
            &mut self.shell
        }
    };
    ($panel:ty, $algo:ty, $id:ident, $salt:literal) => {
        $crate::panels::shell::shell_regions!($panel, $algo, $id, $salt, controls_ui, canvas_ui);
    };
    ($panel:ty, $algo:ty, $id:ident, $salt:literal, $controls:ident, $canvas:ident) => {
        $crate::panels::shell::shell_regions!(access $algo, $id, $salt);
        fn controls_ui(&mut self, ui: &mut egui::Ui, env: $crate::panels::Env) {
            <$panel>::$controls(self, ui, env.lang);
        }
        fn canvas_ui(&mut self, ui: &mut egui::Ui, step: usize, env: $crate::panels::Env) {
            <$panel>::$canvas(self, ui, step, env.lang);
        }
    };
}
pub(crate) use shell_regions;

/// Inside `impl SteppedPanel`, for a panel whose field `input` is the algorithm's input as it
/// is: `input` returns a copy of it, and `load_task` replaces it by a task's, read by
/// `practice::load_plain` or, for exact numbers, `practice::load_exact` (the argument).
macro_rules! plain_input {
    ($load:ident) => {
        fn load_task(&mut self, input: &serde_json::Value) -> bool {
            $crate::panels::practice::$load(&mut self.input, input)
        }

        fn input(
            &self,
            _lang: cg_core::Lang,
        ) -> Result<<Self::Algo as $crate::panels::shell::Algorithm>::Input, String> {
            Ok(self.input.clone())
        }
    };
}
pub(crate) use plain_input;

/// Inside `impl SteppedPanel`, for a panel of several topics by its `mode` (a field) whose
/// `task()` is the computation of the mode: `input` returns the task, and `topic` the topic of
/// the task set (so that switching the mode keeps it) or else the mode's.
macro_rules! mode_topics {
    ($($mode:path => $topic:path),+ $(,)?) => {
        fn input(
            &self,
            _lang: cg_core::Lang,
        ) -> Result<<Self::Algo as $crate::panels::shell::Algorithm>::Input, String> {
            Ok(self.task())
        }

        fn topic(&self) -> Option<cg_core::trainer::Topic> {
            let set = self.shell.practice.task_topic();
            if let Some(t) = set.filter(|t| [$($topic),+].contains(t)) {
                return Some(t);
            }
            Some(match self.mode {
                $($mode => $topic,)+
            })
        }
    };
}
pub(crate) use mode_topics;
