//! The stance set S: which feet are on the ground (paper §IV-A). The whole-body Jacobians need
//! at least three; this project's gaits swing at most one foot, so a three-foot stance names
//! the swing foot.

use crate::error::Error;
use crate::model::{Leg, NUM_LEGS};

/// A set of stance feet, stored as a bit mask over the legs in public order.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct StanceSet(u8);

impl StanceSet {
    /// All four feet on the ground.
    pub const ALL: StanceSet = StanceSet(0b1111);

    /// The set of the feet whose flag is true (FL, FR, HL, HR order); any count is allowed.
    pub fn from_flags(flags: [bool; NUM_LEGS]) -> StanceSet {
        StanceSet(
            flags
                .iter()
                .enumerate()
                .fold(0, |acc, (i, &f)| acc | ((f as u8) << i)),
        )
    }

    /// Every foot on the ground except `swing`.
    pub fn without(swing: Leg) -> StanceSet {
        StanceSet(0b1111 & !(1 << swing.index()))
    }

    /// Whether `leg` is in stance.
    pub fn contains(self, leg: Leg) -> bool {
        self.0 & (1 << leg.index()) != 0
    }

    /// Number of stance feet.
    pub fn count(self) -> usize {
        self.0.count_ones() as usize
    }

    /// Stance flags in public order.
    pub fn flags(self) -> [bool; NUM_LEGS] {
        Leg::ALL.map(|l| self.contains(l))
    }

    /// The stance legs in public order.
    pub fn legs(self) -> impl Iterator<Item = Leg> {
        Leg::ALL.into_iter().filter(move |l| self.contains(*l))
    }

    /// The swing foot when exactly three feet are in stance.
    pub fn swing_leg(self) -> Option<Leg> {
        (self.count() == 3).then(|| Leg::ALL.into_iter().find(|l| !self.contains(*l)))?
    }

    /// Fails unless at least three feet are in stance, as the whole-body Jacobians require.
    pub fn require_support(self) -> Result<(), Error> {
        if self.count() >= 3 {
            Ok(())
        } else {
            Err(Error::Stance(format!(
                "{} stance feet; the whole-body Jacobians need at least 3",
                self.count()
            )))
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn swing_leg_of_three_foot_stance() {
        let s = StanceSet::from_flags([true, false, true, true]);
        assert_eq!(s.count(), 3);
        assert_eq!(s.swing_leg(), Some(Leg::FR));
        assert_eq!(StanceSet::without(Leg::HL).swing_leg(), Some(Leg::HL));
        assert_eq!(StanceSet::ALL.swing_leg(), None);
        assert!(StanceSet::from_flags([true, false, false, true])
            .require_support()
            .is_err());
    }
}
