//! Which terrain an environment stands on, with its documented defaults.

use super::boards::{generate, validate_difficulty, TerrainKind};
use super::height_map::HeightMap;
use crate::error::Error;

/// The terrain of an environment: a kind of board and its difficulty. Each episode gets its
/// own board, generated from the episode's seed.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct TerrainOptions {
    /// The kind of board. Default [`TerrainKind::Flat`] (the flat ground, bit for bit the
    /// environment without a terrain).
    pub kind: TerrainKind,
    /// Obstacle height as a fraction of the program's 10.7 cm, in [0, 1]
    /// ([`super::boards::MAX_OBSTACLE_HEIGHT`]). Default 0.4 (4.3 cm, the goal of
    /// obstacles of at least 4 cm). Ignored on the flat ground.
    pub difficulty: f64,
}

impl Default for TerrainOptions {
    fn default() -> Self {
        TerrainOptions {
            kind: TerrainKind::Flat,
            difficulty: 0.4,
        }
    }
}

impl TerrainOptions {
    /// Fails on a difficulty outside [0, 1] or not finite.
    pub fn validate(&self) -> Result<(), Error> {
        validate_difficulty(self.difficulty)
    }

    /// The board of the episode seeded `seed`, or `None` on the flat ground.
    pub fn board(&self, seed: u64) -> Result<Option<HeightMap>, Error> {
        if self.kind == TerrainKind::Flat {
            return Ok(None);
        }
        generate(self.kind, self.difficulty, seed).map(Some)
    }
}
