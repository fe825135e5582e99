//! What every UI test shares: the workbench in a 1500 × 940 window, rendered with wgpu on the
//! CPU, after three frames.

use cg_workbench::WorkbenchApp;
use egui_kittest::Harness;

/// A harness showing `app` in a 1500 × 940 window, three frames in.
pub fn harness(app: WorkbenchApp) -> Harness<'static, WorkbenchApp> {
    let mut h = Harness::builder()
        .with_size([1500.0, 940.0])
        .wgpu()
        .build_ui_state(|ui, app: &mut WorkbenchApp| app.frame_ui(ui), app);
    h.run_steps(3);
    h
}
