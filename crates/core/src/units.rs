//! Units and conventions, stated once.
//!
//! **SI throughout**: length in \[m\], angle in \[rad\], time in \[s\], velocity in \[m/s\],
//! force in \[N\], moment in \[N m\], stress and moduli in \[Pa\], curvature in \[1/m\]. Forces
//! and moments reported by this crate are those **acting on the wheel** (body 1), exerted by the
//! rail. Only file readers accept other units, and only when told (`LengthUnit::Millimetre`).
//!
//! # Frames
//! Every vector is in the **track frame** unless its doc says otherwise; names carry no frame
//! suffix. Quantities of the wheel and of the rail are spelled out as `_wheel` and `_rail`
//! (`s_wheel`, `curvature_rail`, `x_rail`).
//! - **Track frame**: X along the track in the direction of travel, Y lateral positive
//!   to the **left**, Z **up**; origin on the track centreline at the top-of-rail level.
//! - **Sides**: index 0 = right wheel/rail (at -Y; k = 1 in the paper), index 1 = left (+Y; k = 2).
//!   [`Side::sign`] is -1 for the right and +1 for the left side.
//! - **Wheelset intermediate frame**: rotated from the track frame by yaw ψ about Z and
//!   then roll φ about the new X axis; *not* by pitch θ (Sugiyama & Suda 2009, Sec. 2.1). Its
//!   origin is the wheelset centre. Lateral shift `y` (+ left), vertical `z` (+ up, 0 in the
//!   centred rest position), roll φ (+ lifts the left wheel), yaw ψ (+ turns the front left).
//! - **Profile frames** (one per wheel and rail profile): one lateral coordinate `s` per
//!   profile, positive toward the **field side** (away from the track centre), so left and right
//!   profiles are mirror images and one profile object serves both sides. Wheel: rolling radius
//!   `r(s) = r_nominal + f_w(s)`, `s = 0` on the taping line, flange at negative `s`. Rail: head
//!   height `z_r(s) <= 0` below the top of rail, before cant, `s = 0` on the rail axis.
//!
//! # Signs
//! - Contact angle δ: angle between the vertical and the contact normal (from the rail into the
//!   wheel), positive when the normal leans toward the track centre; flange contact is large and
//!   positive.
//! - Creepages (Kalker): ξ longitudinal (`xi`), η lateral (`eta`) \[-\], φ spin (`spin`)
//!   \[1/m\], defined as (velocity of the wheel material point − velocity of the rail material
//!   point) / rolling speed, in the contact frame. Creep forces oppose creepage.
//! - Penetration δn (`penetration`) >= 0 means overlap; a negative value is a gap.

/// Side of the wheelset or track.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, serde::Serialize, serde::Deserialize)]
pub enum Side {
    /// Right side, at negative track Y (index 0; k = 1 in the paper).
    Right = 0,
    /// Left side, at positive track Y (index 1; k = 2 in the paper).
    Left = 1,
}

impl Side {
    /// Both sides, in index order.
    pub const BOTH: [Side; 2] = [Side::Right, Side::Left];

    /// -1 for the right side, +1 for the left: the track-Y direction of the field side.
    #[inline]
    pub fn sign(self) -> f64 {
        match self {
            Side::Right => -1.0,
            Side::Left => 1.0,
        }
    }

    /// 0 for the right side, 1 for the left.
    #[inline]
    pub fn index(self) -> usize {
        self as usize
    }

    /// The other side.
    #[inline]
    pub fn other(self) -> Side {
        match self {
            Side::Right => Side::Left,
            Side::Left => Side::Right,
        }
    }

    /// `"right"` or `"left"`.
    pub fn name(self) -> &'static str {
        match self {
            Side::Right => "right",
            Side::Left => "left",
        }
    }
}

/// Length unit of a profile file.
#[derive(Clone, Copy, Debug, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
pub enum LengthUnit {
    /// Metres (factor 1).
    Metre,
    /// Millimetres (factor 1e-3).
    Millimetre,
}

impl LengthUnit {
    /// Metres per unit.
    pub fn to_metre(self) -> f64 {
        match self {
            LengthUnit::Metre => 1.0,
            LengthUnit::Millimetre => 1e-3,
        }
    }

    /// Parses `"m"` or `"mm"`.
    pub fn parse(name: &str) -> Option<Self> {
        match name.trim() {
            "m" => Some(LengthUnit::Metre),
            "mm" => Some(LengthUnit::Millimetre),
            _ => None,
        }
    }
}

from_names!(Side, "side", "\"right\", \"left\"", {
    "right" => Side::Right,
    "left" => Side::Left,
});
from_names!(LengthUnit, "units", "\"mm\", \"m\"", {
    "mm" => LengthUnit::Millimetre,
    "m" => LengthUnit::Metre,
});
