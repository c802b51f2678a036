//! Terrain for LittleDog: the boards ([`boards`]), generated as height maps ([`height_map`])
//! that the simulation collides with as a parry triangle mesh (`sim::ground`), and the options
//! that choose them ([`options`]).

pub mod boards;
pub mod height_map;
pub mod options;

pub use boards::{generate, TerrainKind, MAX_OBSTACLE_HEIGHT};
pub use height_map::HeightMap;
pub use options::TerrainOptions;
