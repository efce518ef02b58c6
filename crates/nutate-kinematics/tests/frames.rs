//! The paper's frame chain: link DCMs, consistency of the tree, and inertial angular
//! velocities against the dual-number derivative of the DCMs.

use crate::common::{config, max_diff};
use nalgebra::{Matrix3, Vector3};
use nutate_kinematics::{
    ArrayMountParent, ChainCoordinates, Dual, EulerSequence, Frame, FrameChain, rot1, rot3, skew,
};
use proptest::prelude::*;

fn coords_from(v: &[f64; 11]) -> ChainCoordinates<f64> {
    ChainCoordinates {
        alpha1: v[0],
        alpha2: v[1],
        alpha3: v[2],
        delta1: v[3],
        delta2: v[4],
        psi3: v[5],
        phi1: v[6],
        phi2: v[7],
        phi3: v[8],
        gamma3: v[9],
        lambda1: v[10],
    }
}

fn eleven(range: f64) -> impl Strategy<Value = [f64; 11]> {
    proptest::array::uniform11(-range..range)
}

fn readings() -> impl Strategy<Value = FrameChain> {
    prop_oneof![
        Just(FrameChain::new(ArrayMountParent::Platform)),
        Just(FrameChain::new(ArrayMountParent::Rotor)),
    ]
}

#[test]
fn zero_coordinates_give_identity_everywhere() {
    let chain = FrameChain::default();
    let z = ChainCoordinates::<f64>::zero();
    for f in Frame::ALL {
        assert!(
            max_diff(
                &chain.dcm_from_inertial(f, &z).unwrap(),
                &Matrix3::identity()
            ) < 1e-16
        );
    }
    assert_eq!(chain.parent(Frame::ArrayMount), Some(Frame::Platform));
    assert_eq!(
        FrameChain::new(ArrayMountParent::Rotor).parent(Frame::ArrayMount),
        Some(Frame::Rotor)
    );
}

#[test]
fn rotor_spin_only() {
    // ψ3 = ω_s t + β with everything else at rest: ω_R = ω_s a3, ω_A = 0, ω_F = ω_R.
    let chain = FrameChain::default();
    let (w_s, t, beta) = (7.65_f64, 0.37_f64, 0.1_f64);
    let mut q = ChainCoordinates::zero();
    q.psi3 = w_s * t + beta;
    let mut r = ChainCoordinates::zero();
    r.psi3 = w_s;
    let w = |f| chain.angular_velocity(f, &q, &r).unwrap();
    assert!((w(Frame::Rotor) - Vector3::new(0.0, 0.0, w_s)).amax() < 1e-15);
    assert!((w(Frame::Fuel) - Vector3::new(0.0, 0.0, w_s)).amax() < 1e-15);
    assert!(w(Frame::Platform).amax() < 1e-15);
    // Despun array (default reading) does not see the rotor spin.
    assert!(w(Frame::Array).amax() < 1e-15);
    let literal = FrameChain::new(ArrayMountParent::Rotor);
    let w_lit = literal.angular_velocity(Frame::Array, &q, &r).unwrap();
    assert!((w_lit - Vector3::new(0.0, 0.0, w_s)).amax() < 1e-15);
}

#[test]
fn non_finite_coordinate_is_rejected() {
    let mut q = ChainCoordinates::<f64>::zero();
    q.gamma3 = f64::NAN;
    let err = FrameChain::default()
        .dcm_from_parent(Frame::Damper, &q)
        .unwrap_err();
    assert!(matches!(
        err,
        nutate_kinematics::KinematicsError::NonFinite { index: 9, .. }
    ));
}

proptest! {
    #![proptest_config(config())]

    /// Each link is the 3-2-1 DCM of the angles the paper lists for it.
    #[test]
    fn links_are_the_papers_321_angles(v in eleven(3.0)) {
        let chain = FrameChain::default();
        let q = coords_from(&v);
        let s = EulerSequence::S321;
        let link = |f| chain.dcm_from_parent(f, &q).unwrap();
        prop_assert!(max_diff(&link(Frame::Platform), &s.dcm(&[q.alpha3, q.alpha2, q.alpha1]).unwrap()) < 1e-15);
        prop_assert!(max_diff(&link(Frame::Damper), &s.dcm(&[0.0, q.delta2, q.delta1]).unwrap()) < 1e-15);
        prop_assert!(max_diff(&link(Frame::Rotor), &rot3(&q.psi3)) < 1e-15);
        prop_assert!(max_diff(&link(Frame::Fuel), &s.dcm(&[q.phi3, q.phi2, q.phi1]).unwrap()) < 1e-15);
        prop_assert!(max_diff(&link(Frame::ArrayMount), &rot3(&q.gamma3)) < 1e-15);
        prop_assert!(max_diff(&link(Frame::Array), &rot1(&q.lambda1)) < 1e-15);
        prop_assert!(max_diff(&link(Frame::Inertial), &Matrix3::identity()) < 1e-15);
    }

    /// C_XY C_YZ = C_XZ and C_XI = C_X,parent C_parent,I for every frame pair.
    #[test]
    fn tree_is_consistent(chain in readings(), v in eleven(3.0)) {
        let q = coords_from(&v);
        for x in Frame::ALL {
            if let Some(p) = chain.parent(x) {
                let via = chain.dcm_from_parent(x, &q).unwrap() * chain.dcm_from_inertial(p, &q).unwrap();
                prop_assert!(max_diff(&via, &chain.dcm_from_inertial(x, &q).unwrap()) < 1e-14);
            }
            for y in Frame::ALL {
                let xy = chain.dcm(x, y, &q).unwrap();
                let yi = chain.dcm_from_inertial(y, &q).unwrap();
                prop_assert!(max_diff(&(xy * yi), &chain.dcm_from_inertial(x, &q).unwrap()) < 1e-14);
            }
        }
    }

    /// The recursive inertial angular velocity equals the one implied by the derivative of
    /// C_XI computed by the same generic code on dual numbers: Ċ = −[ω×]C. Both exact, so the
    /// tolerance is round-off (|ω| ≤ 11 rad/s here): 1e-13.
    #[test]
    fn angular_velocity_matches_dual_derivative(
        chain in readings(), v in eleven(3.0), w in eleven(1.0),
    ) {
        let q = coords_from(&v);
        let r = coords_from(&w);
        let dual = ChainCoordinates {
            alpha1: Dual::new(v[0], w[0]),
            alpha2: Dual::new(v[1], w[1]),
            alpha3: Dual::new(v[2], w[2]),
            delta1: Dual::new(v[3], w[3]),
            delta2: Dual::new(v[4], w[4]),
            psi3: Dual::new(v[5], w[5]),
            phi1: Dual::new(v[6], w[6]),
            phi2: Dual::new(v[7], w[7]),
            phi3: Dual::new(v[8], w[8]),
            gamma3: Dual::new(v[9], w[9]),
            lambda1: Dual::new(v[10], w[10]),
        };
        for f in Frame::ALL {
            let c = chain.dcm_from_inertial(f, &dual).unwrap();
            let c_re = c.map(|d| d.re);
            let c_dot = c.map(|d| d.eps);
            let omega = chain.angular_velocity(f, &q, &r).unwrap();
            prop_assert!(max_diff(&c_re, &chain.dcm_from_inertial(f, &q).unwrap()) < 1e-15);
            prop_assert!(max_diff(&c_dot, &(-skew(&omega) * c_re)) < 1e-13, "{f}");
        }
    }
}
