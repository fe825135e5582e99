//! Panel 3: Phong lighting, computed by hand as in the exam. The inputs are laid out like an
//! exam sheet, every step of the computation is one line (formula, numbers, result), and the
//! core's renderer draws a sphere with exactly these lights, material and viewer: flat,
//! Gouraud and Phong shading side by side, P and the vectors n̂, l̂, v̂, r̂ drawn on it. A click on
//! the sphere takes P and n from the surface.

use super::Env;
use super::shell::{Algorithm, Shell, SteppedPanel, algorithm, shell_regions};
use cg_core::phong::{self, Phong, PhongError, PhongInput};
use cg_core::phong_scene::{LitSphere, Projector};
use cg_core::render::{Framebuffer, Renderer, Shading};
use cg_core::{Format, Lang};
use glam::DVec3;
use serde::{Deserialize, Serialize};

mod controls;
mod sheet;
mod views;

use views::pixel_at;

/// The most lights the sheet offers (the core takes up to [`phong::MAX_LIGHTS`]).
const SHEET_LIGHTS: usize = 4;
/// The views' background, the same in both themes so the lit sphere reads as a picture.
const TILE_BG: [f32; 3] = [0.2, 0.215, 0.255];
/// The vector arrows' length as a fraction of the sphere's radius.
const ARROW: f64 = 0.5;

/// The Phong panel.
#[derive(Default, Serialize, Deserialize)]
#[serde(default)]
pub struct PhongPanel {
    /// The exam task: P, n, V, material, lights, model and setting.
    pub input: PhongInput,
    /// Player, run, canvas (only the player is saved).
    #[serde(flatten)]
    pub shell: Shell<PhongAlgo>,
    /// The light whose inputs the sheet shows.
    pub light_tab: usize,
    /// The sphere of the 3D view, kept while P and n lie on it (so a click does not move it).
    pub sphere: Option<LitSphere>,
    /// The language and decimals of this frame.
    #[serde(skip)]
    env: Option<Env>,
    /// The renderer, keeping its buffers between frames.
    #[serde(skip)]
    renderer: Renderer,
    /// The rendered views, redone only when the input or the layout changes.
    #[serde(skip)]
    renders: Option<Renders>,
    /// Where the views were shown in the last frame.
    #[serde(skip)]
    last_tiles: Vec<ShownTile>,
    /// The step the sheet scrolls to, and for how many more frames.
    #[serde(skip)]
    scrolled_to: Option<(usize, u8)>,
    /// The format last copied and when (for a short confirmation).
    #[serde(skip)]
    copied: Option<(Format, f64)>,
}

/// One rendered view.
struct TileRender {
    shading: Shading,
    framebuffer: Framebuffer,
    projector: Projector,
}

/// The rendered views and what they were rendered for.
struct Renders {
    key: u64,
    tiles: Vec<TileRender>,
}

/// A view as shown on the screen.
#[derive(Debug, Clone, Copy)]
struct ShownTile {
    shading: Shading,
    /// Screen rectangle (points).
    rect: egui::Rect,
    /// Physical pixels per point.
    ppp: f32,
    projector: Projector,
}

/// What a view shows.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
enum ViewKind {
    /// The sphere rendered with this shading.
    Render(Shading),
    /// The vectors at P seen from the side (drawn, not rendered).
    Side,
}

/// Where a view goes inside the canvas (pixmap pixels).
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
struct TileSpot {
    kind: ViewKind,
    min: [u32; 2],
    size: u32,
}

/// The views and the box for the caption (pixmap pixels), and the canvas height (points).
#[derive(Debug, Clone, PartialEq, Serialize)]
struct ViewsLayout {
    spots: Vec<TileSpot>,
    /// `[x, y, width, height]` of the caption.
    caption: [f32; 4],
    /// True when the caption sits beside the small views (short lines).
    narrow: bool,
    height: f32,
}

algorithm! {
    /// The Phong computation of the core.
    PhongAlgo: PhongInput => Phong, PhongError;
    run: phong::phong
}

impl PhongPanel {
    fn lang(&self) -> Lang {
        self.env.map_or(Lang::De, |e| e.lang)
    }

    fn decimals(&self) -> usize {
        self.env.map_or(4, |e| e.decimals)
    }

    /// After a new run: refits the sphere unless P and n still lie on it.
    fn refit_sphere(&mut self, recomputed: bool) {
        if recomputed && !self.sphere.is_some_and(|s| s.holds(&self.input)) {
            self.sphere = LitSphere::fit(&self.input);
        }
    }

    /// The current run, if the input is valid.
    pub fn run(&self) -> Option<&Phong> {
        self.shell.memo.ok()
    }

    /// Why the input is invalid, in the panel's language.
    pub fn error(&self) -> Option<String> {
        self.shell
            .memo
            .err()
            .map(|e| PhongAlgo::error_text(e, self.lang()))
    }

    /// The screen position of `p_world` in the view with `shading`, as last shown (for tests).
    pub fn screen_of(&self, shading: Shading, p_world: DVec3) -> Option<egui::Pos2> {
        let t = self.last_tiles.iter().find(|t| t.shading == shading)?;
        let px = t.projector.project(p_world)?;
        Some(t.rect.min + egui::vec2(px.x as f32, px.y as f32) / t.ppp)
    }

    /// The colour of the rendered view with `shading` at P's pixel (for tests).
    pub fn pixel_at_p(&self, shading: Shading) -> Option<[u8; 4]> {
        let r = self.renders.as_ref()?;
        let t = r.tiles.iter().find(|t| t.shading == shading)?;
        pixel_at(t, self.input.point)
    }
}

impl SteppedPanel for PhongPanel {
    shell_regions!(access PhongAlgo, Phong, "phong");

    fn load_task(&mut self, input: &serde_json::Value) -> bool {
        crate::panels::practice::load_plain(&mut self.input, input)
    }

    fn task_rules(&self) -> Vec<super::practice::Rule> {
        if self.input.drop_specular_when_unlit {
            return Vec::new();
        }
        vec![super::practice::Rule {
            args: vec!["--keep-unlit-specular".into()],
            en: "the specular term is kept where n̂·l̂ ≤ 0, as the course's formula does",
            de: "der spiegelnde Term bleibt auch bei n̂·l̂ ≤ 0, wie in der Formel des Kurses",
        }]
    }

    fn input(&self, _lang: Lang) -> Result<<PhongAlgo as Algorithm>::Input, String> {
        Ok(self.input.clone())
    }

    fn after_run(&mut self, recomputed: bool) {
        self.refit_sphere(recomputed);
    }

    fn controls_ui(&mut self, ui: &mut egui::Ui, env: Env) {
        self.env = Some(env);
        PhongPanel::controls_ui(self, ui, env.lang);
    }

    fn canvas_ui(&mut self, ui: &mut egui::Ui, step: usize, env: Env) {
        PhongPanel::canvas_ui(self, ui, step, env.lang);
    }
}

impl PhongPanel {
    /// Bounds a saved state to what the controls produce (one to four lights, a tab that
    /// exists); returns the fields changed. The numbers themselves the core checks.
    pub fn sanitize(&mut self) -> Vec<&'static str> {
        use super::bounds;
        let mut changed = self.shell.player.sanitize();
        bounds::len(
            &mut self.input.lights,
            SHEET_LIGHTS,
            "input.lights",
            &mut changed,
        );
        bounds::at_least(
            &mut self.input.lights,
            1,
            || PhongInput::default().lights,
            "input.lights",
            &mut changed,
        );
        bounds::int(
            &mut self.light_tab,
            0,
            self.input.lights.len().saturating_sub(1),
            "light_tab",
            &mut changed,
        );
        changed.dedup();
        changed
    }
}
