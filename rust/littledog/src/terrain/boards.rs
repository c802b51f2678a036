//! LittleDog's terrain boards, in the spirit of DARPA Learning Locomotion's: seeded height
//! maps of rough ground, steps, a slope and a barrier, and a course of them in sequence,
//! their obstacle height set by a difficulty in [0, 1] (legged_gym's terrain levels).
//!
//! Every board runs along +x from a flat start pad around the origin (where the robot stands
//! at reset) and is [`BOARD_LENGTH`] long and [`BOARD_WIDTH`] wide; the same kind, difficulty
//! and seed give the same map, bit for bit.

use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;

use super::height_map::HeightMap;
use crate::error::Error;

/// The obstacle height at difficulty 1, m: the program's largest, 10.7 cm (3.5 in).
pub const MAX_OBSTACLE_HEIGHT: f64 = 0.107;
/// Length of one board along x, m (the program's boards were about 0.6 × 0.6 m; one of these
/// holds a few of the robot's strides at its 11 cm/s).
pub const BOARD_LENGTH: f64 = 1.2;
/// Width of a board along y, m: about four body widths.
pub const BOARD_WIDTH: f64 = 0.8;
/// The flat pad before the first board, from x = −0.4 m to [`PAD_END`].
pub const PAD_END: f64 = 0.3;
/// Height-map spacing, m: 1 cm, the foot's radius, so that an edge is resolved at the scale
/// of a foot.
pub const CELL: f64 = 0.01;

/// The slope board's rise over the obstacle height. Project choice: its 0.4 m ramps then
/// climb 22° at difficulty 1 (16 cm) and 9° at 0.4, below the 40° tilt that counts as a fall.
pub const SLOPE_RISE: f64 = 1.5;

/// The kinds of terrain.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum TerrainKind {
    /// The flat ground (the default; the simulation keeps its own flat ground for it).
    #[default]
    Flat,
    /// Random rocks: rectangular blocks of random size and height up to the obstacle height.
    Rough,
    /// A staircase up and back down, each step up to the obstacle height.
    Steps,
    /// A ramp up to [`SLOPE_RISE`] times the obstacle height, a plateau, and a ramp down.
    Slope,
    /// One bar across the path, the obstacle height tall.
    Barrier,
    /// Rough, steps, slope and barrier in sequence.
    Course,
}

impl TerrainKind {
    /// Every kind, the default first.
    pub const ALL: [TerrainKind; 6] = [
        TerrainKind::Flat,
        TerrainKind::Rough,
        TerrainKind::Steps,
        TerrainKind::Slope,
        TerrainKind::Barrier,
        TerrainKind::Course,
    ];

    /// Public name (what [`str::parse`] takes).
    pub fn name(self) -> &'static str {
        match self {
            TerrainKind::Flat => "flat",
            TerrainKind::Rough => "rough",
            TerrainKind::Steps => "steps",
            TerrainKind::Slope => "slope",
            TerrainKind::Barrier => "barrier",
            TerrainKind::Course => "course",
        }
    }
}

crate::names::public_names!(TerrainKind, "terrain");

/// The height map of `kind` at `difficulty` (in [0, 1]) from `seed`. Fails on a difficulty
/// out of range.
pub fn generate(kind: TerrainKind, difficulty: f64, seed: u64) -> Result<HeightMap, Error> {
    validate_difficulty(difficulty)?;
    let boards = if kind == TerrainKind::Course { 4 } else { 1 };
    let x0 = -0.4;
    let length = PAD_END - x0 + boards as f64 * BOARD_LENGTH + 0.4;
    let nx = (length / CELL).round() as usize + 1;
    let ny = (BOARD_WIDTH / CELL).round() as usize + 1;
    let mut map = HeightMap::flat(x0, -BOARD_WIDTH / 2.0, CELL, nx, ny)?;
    let h = difficulty * MAX_OBSTACLE_HEIGHT;
    // Stream 1: the environment draws its reset noise from stream 0 of the same seed.
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    rng.set_stream(1);
    let parts: Vec<Board> = match kind {
        TerrainKind::Flat => vec![],
        TerrainKind::Course => [
            TerrainKind::Rough,
            TerrainKind::Steps,
            TerrainKind::Slope,
            TerrainKind::Barrier,
        ]
        .iter()
        .enumerate()
        .map(|(k, &b)| Board::new(b, PAD_END + k as f64 * BOARD_LENGTH, h, &mut rng))
        .collect(),
        k => vec![Board::new(k, PAD_END, h, &mut rng)],
    };
    // Ramps first (they set every vertex), then the blocks stand on them.
    map.set_with(|x, _| parts.iter().map(|b| b.ramp_height(x)).fold(0.0, f64::max))?;
    for part in &parts {
        for [x_min, x_max, y_min, y_max, height] in part.blocks() {
            map.raise_block((x_min, x_max), (y_min, y_max), height)?;
        }
    }
    Ok(map)
}

/// One board's shape, starting at x = `start`.
#[derive(Clone, Debug)]
enum Board {
    /// Axis-aligned blocks (x_min, x_max, y_min, y_max, height).
    Blocks(Vec<[f64; 5]>),
    /// Steps up then down: (start, tread, heights of the steps up; the same down).
    Steps {
        start: f64,
        tread: f64,
        heights: Vec<f64>,
    },
    /// A trapezoid ramp: (start, ramp length, plateau length, height).
    Slope {
        start: f64,
        ramp: f64,
        plateau: f64,
        height: f64,
    },
}

impl Board {
    fn new(kind: TerrainKind, start: f64, h: f64, rng: &mut ChaCha8Rng) -> Board {
        match kind {
            TerrainKind::Rough => {
                // About one rock per 5 × 5 cm of board: sizes 4–12 cm, heights up to h.
                let n = (BOARD_LENGTH * BOARD_WIDTH / 0.0025 * 0.4) as usize;
                Board::Blocks(
                    (0..n)
                        .map(|_| {
                            let (sx, sy) =
                                (rng.random_range(0.04..0.12), rng.random_range(0.04..0.12));
                            let x = rng.random_range(start..start + BOARD_LENGTH - sx);
                            let y = rng.random_range(-BOARD_WIDTH / 2.0..BOARD_WIDTH / 2.0 - sy);
                            [x, x + sx, y, y + sy, rng.random_range(0.0..=1.0) * h]
                        })
                        .collect(),
                )
            }
            TerrainKind::Steps => {
                // Three steps up, three down, treads of 15–25 cm (a stride and a half), each
                // rise between half and all of h.
                let tread = rng.random_range(0.15f64..0.25).min(BOARD_LENGTH / 6.0);
                let mut level = 0.0;
                let heights = (0..3)
                    .map(|_| {
                        level += rng.random_range(0.5..=1.0) * h;
                        level
                    })
                    .collect();
                Board::Steps {
                    start: start + (BOARD_LENGTH - 6.0 * tread) / 2.0,
                    tread,
                    heights,
                }
            }
            TerrainKind::Slope => Board::Slope {
                start: start + 0.1,
                ramp: 0.4,
                plateau: BOARD_LENGTH - 1.0,
                height: SLOPE_RISE * h,
            },
            TerrainKind::Barrier => {
                let x = start + rng.random_range(0.3..0.6);
                Board::Blocks(vec![[
                    x,
                    x + 0.05,
                    -BOARD_WIDTH / 2.0,
                    BOARD_WIDTH / 2.0,
                    h,
                ]])
            }
            TerrainKind::Flat | TerrainKind::Course => Board::Blocks(vec![]),
        }
    }

    /// The board's blocks (x_min, x_max, y_min, y_max, height): rocks, a barrier, or the
    /// steps, each a block across the board.
    fn blocks(&self) -> Vec<[f64; 5]> {
        match self {
            Board::Blocks(blocks) => blocks.clone(),
            Board::Steps {
                start,
                tread,
                heights,
            } => {
                let n = heights.len();
                (0..2 * n)
                    .map(|k| {
                        let x = start + k as f64 * tread;
                        let height = heights[if k < n { k } else { 2 * n - 1 - k }];
                        [x, x + tread, -BOARD_WIDTH / 2.0, BOARD_WIDTH / 2.0, height]
                    })
                    .collect()
            }
            Board::Slope { .. } => vec![],
        }
    }

    /// The slope board's height at `x` (0 for the other boards).
    fn ramp_height(&self, x: f64) -> f64 {
        let Board::Slope {
            start,
            ramp,
            plateau,
            height,
        } = self
        else {
            return 0.0;
        };
        let u = x - start;
        if u <= 0.0 || u >= 2.0 * ramp + plateau {
            0.0
        } else if u < *ramp {
            height * u / ramp
        } else if u <= ramp + plateau {
            *height
        } else {
            height * (2.0 * ramp + plateau - u) / ramp
        }
    }
}

/// Fails unless `difficulty` is finite and in [0, 1].
pub fn validate_difficulty(difficulty: f64) -> Result<(), Error> {
    if difficulty.is_finite() && (0.0..=1.0).contains(&difficulty) {
        Ok(())
    } else {
        Err(Error::invalid(
            "terrain_difficulty",
            format!("must be in [0, 1], got {difficulty}"),
        ))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn boards_are_seeded_bounded_and_flat_at_the_start() {
        for kind in TerrainKind::ALL {
            for difficulty in [0.0, 0.4, 1.0] {
                let a = generate(kind, difficulty, 7).unwrap();
                assert_eq!(
                    a,
                    generate(kind, difficulty, 7).unwrap(),
                    "{kind:?}: seeded"
                );
                let cap = if kind == TerrainKind::Slope {
                    SLOPE_RISE * MAX_OBSTACLE_HEIGHT
                } else {
                    3.0 * MAX_OBSTACLE_HEIGHT
                };
                assert!(
                    a.max_height() <= cap * difficulty + 1e-12,
                    "{kind:?} {difficulty}"
                );
                // The start pad is flat, where the robot stands at reset.
                for (x, y) in [(-0.3, 0.0), (0.0, 0.2), (0.25, -0.3)] {
                    assert_eq!(a.height_at(x, y), 0.0, "{kind:?}");
                }
            }
            if kind != TerrainKind::Flat {
                let a = generate(kind, 1.0, 7).unwrap();
                assert!(
                    a.max_height() >= 0.5 * MAX_OBSTACLE_HEIGHT,
                    "{kind:?} has obstacles"
                );
                let b = generate(kind, 1.0, 8).unwrap();
                if kind == TerrainKind::Rough || kind == TerrainKind::Course {
                    assert_ne!(a, b, "{kind:?}: another seed, another board");
                }
            }
        }
        assert!(generate(TerrainKind::Rough, 1.5, 0).is_err());
        assert!(generate(TerrainKind::Rough, f64::NAN, 0).is_err());
        assert!("cobbles".parse::<TerrainKind>().is_err());
        assert_eq!(
            "course".parse::<TerrainKind>().unwrap(),
            TerrainKind::Course
        );
    }

    #[test]
    fn the_barrier_is_the_obstacle_height_tall_and_spans_the_board() {
        let m = generate(TerrainKind::Barrier, 0.5, 3).unwrap();
        let h = 0.5 * MAX_OBSTACLE_HEIGHT;
        assert!((m.max_height() - h).abs() < 1e-12);
        let ((x0, x1), _) = m.extent();
        let peak_x = (0..((x1 - x0) / CELL) as usize)
            .map(|k| x0 + k as f64 * CELL)
            .find(|&x| m.height_at(x, 0.0) == h)
            .unwrap();
        for y in [-0.35, 0.0, 0.35] {
            assert!((m.height_at(peak_x, y) - h).abs() < 1e-12);
        }
    }
}
