//! The integration tests of `nutate-modal`, one binary: file forms, node-table integrals
//! against closed forms and an independent point-mass expansion, the effective-mass sum
//! rules on complete and truncated sets of discrete models, and malformed input.

mod convergence;
mod discrete;
mod forms;
mod malformed;
mod properties;
mod residual;
mod rotary;
mod sum_rules;

/// A small modal CSV used by several modules (a 2 kg point mass at 1 m with its bending
/// mode: P_z = 2, H_y = −2, inertia diag(0, 2, 2)).
pub fn forms_sample_csv() -> String {
    "# sample\n\
     [rigid]\n\
     quantity,x,y,z\n\
     mass_kg,2\n\
     first_moment_kg_m,2,0,0\n\
     inertia_kg_m2,0,0,0\n\
     inertia_kg_m2,0,2,0\n\
     inertia_kg_m2,0,0,2\n\
     [modes]\n\
     name,frequency_rad_s,modal_mass_kg,px_kg,py_kg,pz_kg,hx_kg_m,hy_kg_m,hz_kg_m\n\
     b1,6.25,1,0,0,1.4142135623730951,0,-1.4142135623730951,0\n"
        .to_string()
}
