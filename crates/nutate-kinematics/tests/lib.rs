//! Integration tests of `nutate-kinematics`: rotations, Euler sequences, genericity (dual
//! numbers), quaternions, the paper's frame chain and inertia properties.

mod common;
mod euler_rates;
mod extraction;
mod frames;
mod inertia;
mod quaternions;
mod rotations;
