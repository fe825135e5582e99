//! Widgets shared by every panel: the step player, the trace views, number editors.

pub mod controls;
pub mod number;
pub mod player;
pub mod trace_view;
