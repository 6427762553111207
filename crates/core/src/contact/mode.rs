//! The string-valued choices of the contact element: the mode and the hybrid rule's options.
//!
//! Each parses from its name with `FromStr` (case and surrounding blanks ignored) and
//! returns [`NameError`](crate::error::NameError) naming the option, the value and the valid
//! names otherwise, so that every binding reports a bad string the same way.

use serde::{Deserialize, Serialize};

/// Which contact search the element uses. The default is [`Hybrid`](Self::Hybrid), the
/// paper's method (and the default mode of a Python `wheelrail.simulate` run).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum ContactMode {
    /// On-line search every evaluation: nodal detection of every contact (tread and flange)
    /// refined by Newton (Sugiyama & Suda 2009, Sec. 3.1).
    Online,
    /// Contact table only: points from the rigid table, penetration by Eq. 6 at the table's
    /// surface parameters, Hertz force (the classic method; Sec. 3.2).
    Offline,
    /// The paper's method (Sec. 3.3): the table on the tread; the Newton search seeded by the
    /// table once the table's contact angle passes the threshold or its second-point gap says a
    /// second contact is near.
    #[default]
    Hybrid,
}

impl ContactMode {
    /// All modes.
    pub const ALL: [ContactMode; 3] = [
        ContactMode::Online,
        ContactMode::Offline,
        ContactMode::Hybrid,
    ];

    /// `"online"`, `"offline"` or `"hybrid"`.
    pub fn name(self) -> &'static str {
        match self {
            ContactMode::Online => "online",
            ContactMode::Offline => "offline",
            ContactMode::Hybrid => "hybrid",
        }
    }

    /// Whether the mode needs a contact table.
    pub fn uses_table(self) -> bool {
        !matches!(self, ContactMode::Online)
    }
}

/// Which wheels the hybrid mode takes on-line when one wheel's trigger fires.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Switching {
    /// Each wheel leaves the table on its own trigger (the paper's rule, Sec. 3.3: "the
    /// off-line search ... is switched to the on-line search when the contact point jumps to
    /// the flange region"; the contact point is one wheel's). The default.
    #[default]
    Wheel,
    /// Any wheel's trigger takes both wheels on-line (the rule of earlier versions).
    Wheelset,
}

impl Switching {
    /// `"wheel"` or `"wheelset"`.
    pub fn name(self) -> &'static str {
        match self {
            Switching::Wheel => "wheel",
            Switching::Wheelset => "wheelset",
        }
    }
}

/// Where the hybrid's on-line Newton search of a wheel starts.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Seeding {
    /// From the table's point(s) at the current (y, yaw) (the paper, Sec. 3.3: "the point
    /// predicted by the table is then used as an initial estimate for the on-line iterative
    /// procedure"), and from the wheel's previous points as well while it stays on-line (a
    /// loaded tread point the table no longer lists). The default.
    #[default]
    Table,
    /// From the wheel's previous points first; a table point only where it may lead to a
    /// point not found yet (it jumped, or is new). The rule of earlier versions, kept as a
    /// measured option (fewer Newton iterations on the flange, where the table's rigid point
    /// is far from the indented one).
    Previous,
}

impl Seeding {
    /// `"table"` or `"previous"`.
    pub fn name(self) -> &'static str {
        match self {
            Seeding::Table => "table",
            Seeding::Previous => "previous",
        }
    }
}

/// What the offline and hybrid modes do when the wheelset leaves the table's axes.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum TableExit {
    /// Use the values at the table's edge and flag the evaluation
    /// ([`ContactForces::clamped`](super::ContactForces::clamped)); the hybrid mode goes
    /// on-line with a full search there. The default.
    #[default]
    Clamp,
    /// Stop with [`ElementError::OutsideTable`](crate::error::ElementError::OutsideTable)
    /// (the pose and the table's range).
    Error,
}

impl TableExit {
    /// `"clamp"` or `"error"`.
    pub fn name(self) -> &'static str {
        match self {
            TableExit::Clamp => "clamp",
            TableExit::Error => "error",
        }
    }
}

from_names!(ContactMode, "contact mode", "\"online\", \"offline\", \"hybrid\"", {
    "online" => ContactMode::Online,
    "offline" => ContactMode::Offline,
    "hybrid" => ContactMode::Hybrid,
});
from_names!(Switching, "switching", "\"wheel\", \"wheelset\"", {
    "wheel" => Switching::Wheel,
    "wheelset" => Switching::Wheelset,
});
from_names!(Seeding, "seeding", "\"table\", \"previous\"", {
    "table" => Seeding::Table,
    "previous" => Seeding::Previous,
});
from_names!(TableExit, "table_exit", "\"clamp\", \"error\"", {
    "clamp" => TableExit::Clamp,
    "error" => TableExit::Error,
});

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn names_round_trip_and_bad_names_say_what_is_valid() {
        for m in ContactMode::ALL {
            assert_eq!(m.name().parse::<ContactMode>().unwrap(), m);
        }
        assert_eq!(
            " Hybrid ".parse::<ContactMode>().unwrap(),
            ContactMode::Hybrid
        );
        assert_eq!(
            "WHEELSET".parse::<Switching>().unwrap(),
            Switching::Wheelset
        );
        assert_eq!("previous".parse::<Seeding>().unwrap(), Seeding::Previous);
        assert_eq!("error".parse::<TableExit>().unwrap(), TableExit::Error);
        let e = "hybird".parse::<ContactMode>().unwrap_err();
        assert_eq!(e.option, "contact mode");
        assert_eq!(e.value, "hybird");
        assert!(
            e.to_string()
                .contains("\"online\", \"offline\", \"hybrid\""),
            "{e}"
        );
        let e = "both".parse::<Switching>().unwrap_err();
        assert_eq!(e.option, "switching");
        assert!("".parse::<Seeding>().is_err());
        assert!("clamped".parse::<TableExit>().is_err());
    }
}
