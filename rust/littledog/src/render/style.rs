//! The chosen values of the picture, in one place: the camera defaults and the limits the
//! options are validated against (public, re-exported by [`super`]), the sizes the drawing uses
//! ([`size`]) and its colours ([`palette`]).

use std::f64::consts::PI;

/// Default frame width, px.
pub const DEFAULT_WIDTH: u32 = 480;
/// Default frame height, px.
pub const DEFAULT_HEIGHT: u32 = 360;
/// Largest accepted frame width or height, px.
pub const MAX_IMAGE_SIZE: u32 = 4096;
/// Default camera distance from the look-at point, m.
pub const DEFAULT_DISTANCE: f64 = 0.7;
/// Default camera azimuth: direction from the look-at point to the camera, counter-clockwise
/// from world +x, rad. 135° puts the camera behind-left of a robot walking along +x.
pub const DEFAULT_AZIMUTH: f64 = 0.75 * PI;
/// Default camera elevation above the horizontal, rad (25°).
pub const DEFAULT_ELEVATION: f64 = 25.0 * PI / 180.0;
/// Default vertical field of view, rad (45°).
pub const DEFAULT_FOV_Y: f64 = 45.0 * PI / 180.0;
/// Default height of the look-at point above the ground, m (between the feet and the body of
/// the standing robot).
pub const DEFAULT_TARGET_HEIGHT: f64 = 0.08;
/// Default grid square size, m.
pub const DEFAULT_GRID_SPACING: f64 = 0.1;
/// Default half-size of the gridded square around the look-at point, m (the ground beyond is
/// plain).
pub const DEFAULT_GRID_EXTENT: f64 = 3.0;
/// Accepted camera distances, m.
pub const DISTANCE_RANGE: (f64, f64) = (0.05, 100.0);
/// Largest accepted |elevation|, rad (89°; the camera may not look straight down or up).
pub const MAX_ELEVATION: f64 = 89.0 * PI / 180.0;
/// Accepted vertical fields of view, rad (1° to 170°).
pub const FOV_Y_RANGE: (f64, f64) = (PI / 180.0, 170.0 * PI / 180.0);
/// Largest accepted |target_height|, m.
pub const MAX_TARGET_HEIGHT: f64 = 100.0;
/// Smallest accepted grid spacing, m.
pub const MIN_GRID_SPACING: f64 = 1e-3;
/// Most grid lines per direction (bounds `2 * grid_extent / grid_spacing`).
pub const MAX_GRID_LINES: f64 = 2000.0;

/// Sizes and drawing constants (world sizes in m, screen sizes in px).
pub(super) mod size {
    /// Near clipping distance in front of the camera, m.
    pub const NEAR: f64 = 0.01;
    /// The frustum is widened by this much on every side so anti-aliased edges of clipped
    /// shapes stay off screen, px.
    pub const CLIP_MARGIN_PX: f64 = 4.0;
    /// Every this many grid lines is a darker major line (1 m with 0.1 m squares).
    pub const GRID_MAJOR_EVERY: f64 = 10.0;
    /// Grid lines fade out with depth where their squares shrink on screen from the second
    /// value (full intensity) to the first (invisible), px.
    pub const GRID_FADE_PX: (f64, f64) = (2.0, 6.0);
    /// The grid's fade is drawn in this many steps of constant opacity, each within half a
    /// step (1/64) of the exact intensity: under one 8-bit level of the contrast between the
    /// major lines and the ground.
    pub const GRID_FADE_STEPS: usize = 32;
    /// Hip-roll link (roll → pitch joint) thickness, m.
    pub const HIP_WIDTH: f64 = 0.016;
    /// Upper leg (pitch joint → knee) thickness, m.
    pub const UPPER_WIDTH: f64 = 0.016;
    /// Lower leg (knee → foot) thickness, m.
    pub const LOWER_WIDTH: f64 = 0.011;
    /// Knee joint disc radius, m.
    pub const KNEE_RADIUS: f64 = 0.009;
    /// Leg shadow thickness, m.
    pub const LEG_SHADOW_WIDTH: f64 = 0.013;
    /// Half-length of the COM cross arms, m.
    pub const COM_CROSS: f64 = 0.018;
    /// COM cross line width, px.
    pub const COM_LINE_PX: f32 = 2.5;
    /// ZMP ring radius, m.
    pub const ZMP_RADIUS: f64 = 0.01;
    /// ZMP ring line width, px.
    pub const ZMP_LINE_PX: f32 = 1.5;
    /// Support polygon outline width, px.
    pub const SUPPORT_LINE_PX: f32 = 1.5;
    /// Body edge line width, px.
    pub const BODY_EDGE_PX: f32 = 1.0;
    /// Vertices of a circle drawn on the ground.
    pub const GROUND_CIRCLE_SEGMENTS: usize = 20;
    /// Thinnest and thickest strokes, px.
    pub const STROKE_PX_RANGE: (f64, f64) = (0.75, 200.0);
    /// Smallest and largest disc radii, px.
    pub const DISC_PX_RANGE: (f64, f64) = (1.0, 400.0);
    /// A leg point this close to, or beyond, a visible body face's plane puts the leg in
    /// front of the body in the painter's order, m.
    pub const FRONT_TOLERANCE: f64 = 0.004;
    /// Direction towards the light (world frame, need not be unit): above, behind-left.
    pub const LIGHT: [f64; 3] = [-0.35, 0.45, 1.0];
    /// Lambert shading: colour scale = AMBIENT + DIFFUSE * max(0, n · light).
    pub const AMBIENT: f64 = 0.45;
    /// See [`AMBIENT`].
    pub const DIFFUSE: f64 = 0.55;
    /// The terrain's relief is drawn within this distance of the look-at point, m (beyond
    /// the default camera's view).
    pub const TERRAIN_RADIUS: f64 = 1.2;
    /// Resolution of the drawn relief, m (the physics' is 1 cm; 2 cm draws a quarter of the
    /// triangles and still shows a rock's edge).
    pub const TERRAIN_STEP: f64 = 0.02;
}

/// Colours, RGBA (straight alpha).
pub(super) mod palette {
    /// Sky (above the horizon).
    pub const SKY: [u8; 4] = [206, 221, 236, 255];
    /// Ground plane.
    pub const GROUND: [u8; 4] = [236, 236, 231, 255];
    /// Terrain relief (shaded per triangle): the program's boards were wood and rock.
    pub const TERRAIN: [u8; 4] = [186, 160, 122, 255];
    /// Minor grid lines.
    pub const GRID_MINOR: [u8; 4] = [208, 208, 203, 255];
    /// Major grid lines.
    pub const GRID_MAJOR: [u8; 4] = [182, 182, 177, 255];
    /// Support polygon fill.
    pub const SUPPORT_FILL: [u8; 4] = [70, 180, 100, 60];
    /// Support polygon outline.
    pub const SUPPORT_LINE: [u8; 4] = [40, 140, 70, 200];
    /// Shadow (one translucent layer, overlaps do not darken twice).
    pub const SHADOW: [u8; 4] = [20, 20, 30, 64];
    /// COM ground projection cross.
    pub const COM: [u8; 4] = [200, 30, 120, 255];
    /// ZMP ring.
    pub const ZMP: [u8; 4] = [40, 90, 220, 255];
    /// Body box base colour (shaded per face).
    pub const BODY: [u8; 4] = [235, 140, 30, 255];
    /// Body box edges.
    pub const BODY_EDGE: [u8; 4] = [110, 62, 14, 255];
    /// Hip-roll links.
    pub const HIP: [u8; 4] = [60, 64, 72, 255];
    /// Upper legs.
    pub const UPPER: [u8; 4] = [72, 78, 90, 255];
    /// Lower legs.
    pub const LOWER: [u8; 4] = [120, 126, 138, 255];
    /// Knee discs.
    pub const KNEE: [u8; 4] = [45, 48, 55, 255];
    /// Feet touching the ground.
    pub const FOOT_CONTACT: [u8; 4] = [40, 170, 70, 255];
    /// Feet in the air.
    pub const FOOT_AIR: [u8; 4] = [215, 55, 50, 255];
}
