//! Physical constants (SI) and the paper's canonical units.

/// Earth's gravitational parameter μ, m³/s² (EGM96 / WGS-84 value).
pub const MU_EARTH: f64 = 3.986_004_418e14;
/// Earth's equatorial radius, m (WGS-84); also the paper's length unit, one Earth radius (ER).
pub const R_EARTH: f64 = 6_378_137.0;
/// Second zonal harmonic J2 (EGM96, unnormalised, dimensionless).
pub const J2_EARTH: f64 = 1.082_626_68e-3;
/// Third zonal harmonic J3 (EGM96, unnormalised).
pub const J3_EARTH: f64 = -2.532_656_5e-6;
/// Fourth zonal harmonic J4 (EGM96, unnormalised).
pub const J4_EARTH: f64 = -1.619_621_6e-6;
/// Earth's rotation rate, rad/s (IERS nominal).
pub const OMEGA_EARTH: f64 = 7.292_115e-5;
/// WGS-84 flattening (for geodetic ground-station coordinates).
pub const FLATTENING: f64 = 1.0 / 298.257_223_563;
/// Speed of light in vacuum, m/s (exact).
pub const SPEED_OF_LIGHT: f64 = 299_792_458.0;

/// Metres → the paper's Earth radii.
#[must_use]
pub fn m_to_er(m: f64) -> f64 {
    m / R_EARTH
}

/// The paper's Earth radii → metres.
#[must_use]
pub fn er_to_m(er: f64) -> f64 {
    er * R_EARTH
}

/// m/s → the paper's velocity unit ER/s.
#[must_use]
pub fn mps_to_er_per_s(v: f64) -> f64 {
    v / R_EARTH
}

/// The paper's ER/s → m/s.
#[must_use]
pub fn er_per_s_to_mps(v: f64) -> f64 {
    v * R_EARTH
}
