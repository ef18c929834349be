//! The page's constants: playback speeds, the plots' window, the basin's
//! grid, the domain map's slice.

/// Playback speeds offered.
pub const SPEEDS: [f64; 5] = [0.1, 0.25, 0.5, 1.0, 2.0];

/// The return map's N on offer (the basin's most steps per cell).
pub const BASIN_STEPS: [u32; 6] = [5, 10, 20, 30, 50, 100];

/// The largest N a link may ask of the return map's basin (the CLI
/// allows more; the page keeps a basin within seconds).
pub const MAX_BASIN_STEPS: u32 = 500;

/// The return map's basin grid: `BASIN_BLOCKS` blocks of
/// `BASIN_COARSE` cells along Δx and y (walking; running: y only,
/// `BASIN_RUNNING_BLOCKS`), computed first at the blocks' corners.
pub const BASIN_COARSE: usize = 16;
/// Blocks along (Δx, y) of a walking basin: 193 × 129 cells.
pub const BASIN_BLOCKS: (usize, usize) = (12, 8);
/// Blocks along y of a running basin: 257 cells.
pub const BASIN_RUNNING_BLOCKS: usize = 16;
/// Points of the running map's graph in the cobweb.
pub const COBWEB_POINTS: u32 = 240;
/// Apexes the return map's trail keeps.
pub const SECTION_TRAIL: usize = 400;

/// Seconds of simulated time the live plots show.
pub const PLOT_WINDOW: f64 = 3.0;
/// Interval (s of simulated time) between plotted samples.
pub const SAMPLE_DT: f64 = 1.0 / 200.0;
/// COM positions the trail keeps.
pub const TRAIL_POINTS: usize = 2400;

/// The map's slice (figure 4b's window; defined beside the map's schedule).
pub use bslip::schedule::MAP_SLICE;
