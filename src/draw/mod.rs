//! Drawing plots: the canvas renderer (plotters draws the frame, the 2D
//! context the tick labels and curves, at the device's pixel ratio) and the
//! wire form in which a plot crosses to the plot worker.

pub mod canvas;
pub mod wire;
