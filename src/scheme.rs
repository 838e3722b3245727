//! The candidate schemes, one module each. Each has one candidate generator, which both the step
//! and the trace's replay drive, so a step and its trace can never disagree.

pub(crate) mod classic;
pub(crate) mod dense;
