//! Validation of an [`ArrayConfig`]: the parameter checks of [`crate::config`] and then the
//! tension against the critical tension of every class ([`crate::critical`]), which needs
//! valid parameters to be computed.

use crate::config::ArrayConfig;
use crate::error::ModesError;
use crate::memo::Memo;

impl ArrayConfig {
    /// Every problem of the section, each naming field, value and constraint: non-positive or
    /// non-finite dimensions, densities, stiffness or tension; negative tip properties; zero
    /// modes; tension at or above the critical tension of any class.
    #[must_use]
    pub fn validate(&self) -> Vec<ModesError> {
        // Asked again for the same array by every validation of a sweep's points: the
        // critical-tension search is the expensive part (crate::memo).
        static KEPT: Memo<Vec<ModesError>> = Memo::new();
        KEPT.get_or(self.bits(), || self.validate_afresh())
    }

    /// [`validate`](Self::validate) computed afresh, without the record of earlier answers.
    pub(crate) fn validate_afresh(&self) -> Vec<ModesError> {
        let mut out = self.parameter_problems();
        if out.is_empty()
            && let Err(e) = crate::critical::check_below_critical(self)
        {
            out.push(e);
        }
        out
    }

    /// `Ok(())` when [`Self::validate`] finds nothing, else its first problem.
    ///
    /// # Errors
    /// The first problem found by [`Self::validate`].
    pub fn check(&self) -> Result<(), ModesError> {
        match self.validate().into_iter().next() {
            None => Ok(()),
            Some(e) => Err(e),
        }
    }
}
