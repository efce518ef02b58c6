//! Matrices in human and program readable form: nested row-major lists (`[[a, b], [c, d]]`)
//! instead of nalgebra's internal column-major `[data, rows, cols]`, and vectors as plain lists
//! (`[a, b, c]`, not `[[a, b, c], 3, null]`). Use with
//! `#[serde(with = "nutate_core::serde_rows::dmatrix")]` (or `matrix3`, `vec_matrix3`, `dvector`).

/// A dynamic matrix as a list of rows; rows of unequal length are refused.
pub mod dmatrix {
    use nalgebra::DMatrix;
    use serde::de::Error as _;
    use serde::{Deserialize, Deserializer, Serialize, Serializer};

    /// Serializes `m` as a list of rows.
    ///
    /// # Errors
    /// The serializer's.
    pub fn serialize<S: Serializer>(m: &DMatrix<f64>, s: S) -> Result<S::Ok, S::Error> {
        super::rows(m.nrows(), m.ncols(), |i, j| m[(i, j)]).serialize(s)
    }

    /// Deserializes a list of rows of equal length.
    ///
    /// # Errors
    /// Rows of unequal length, or the deserializer's.
    pub fn deserialize<'de, D: Deserializer<'de>>(d: D) -> Result<DMatrix<f64>, D::Error> {
        let rows = Vec::<Vec<f64>>::deserialize(d)?;
        let n = rows.len();
        let m = rows.first().map_or(0, Vec::len);
        if let Some((i, r)) = rows.iter().enumerate().find(|(_, r)| r.len() != m) {
            return Err(D::Error::custom(format!(
                "matrix row {i} has {} entries, row 0 has {m}",
                r.len()
            )));
        }
        Ok(DMatrix::from_fn(n, m, |i, j| rows[i][j]))
    }
}

/// A 3 × 3 matrix as three rows of three.
pub mod matrix3 {
    use nalgebra::Matrix3;
    use serde::{Deserialize, Deserializer, Serialize, Serializer};

    /// Serializes `m` as three rows.
    ///
    /// # Errors
    /// The serializer's.
    pub fn serialize<S: Serializer>(m: &Matrix3<f64>, s: S) -> Result<S::Ok, S::Error> {
        let r = |i: usize| [m[(i, 0)], m[(i, 1)], m[(i, 2)]];
        [r(0), r(1), r(2)].serialize(s)
    }

    /// Deserializes three rows of three.
    ///
    /// # Errors
    /// Not exactly 3 × 3, or the deserializer's.
    pub fn deserialize<'de, D: Deserializer<'de>>(d: D) -> Result<Matrix3<f64>, D::Error> {
        let rows = <[[f64; 3]; 3]>::deserialize(d)?;
        Ok(Matrix3::from_fn(|i, j| rows[i][j]))
    }
}

/// A list of 3 × 3 matrices, each as three rows of three.
pub mod vec_matrix3 {
    use nalgebra::Matrix3;
    use serde::{Deserialize, Deserializer, Serialize, Serializer};

    /// Serializes each matrix as three rows.
    ///
    /// # Errors
    /// The serializer's.
    pub fn serialize<S: Serializer>(v: &[Matrix3<f64>], s: S) -> Result<S::Ok, S::Error> {
        let rows = |m: &Matrix3<f64>| {
            let r = |i: usize| [m[(i, 0)], m[(i, 1)], m[(i, 2)]];
            [r(0), r(1), r(2)]
        };
        v.iter().map(rows).collect::<Vec<_>>().serialize(s)
    }

    /// Deserializes a list of 3 × 3 row lists.
    ///
    /// # Errors
    /// An entry not exactly 3 × 3, or the deserializer's.
    pub fn deserialize<'de, D: Deserializer<'de>>(d: D) -> Result<Vec<Matrix3<f64>>, D::Error> {
        let v = Vec::<[[f64; 3]; 3]>::deserialize(d)?;
        Ok(v.iter()
            .map(|rows| Matrix3::from_fn(|i, j| rows[i][j]))
            .collect())
    }
}

/// A dynamic column vector as a plain list.
pub mod dvector {
    use nalgebra::DVector;
    use serde::{Deserialize, Deserializer, Serialize, Serializer};

    /// Serializes `v` as a list.
    ///
    /// # Errors
    /// The serializer's.
    pub fn serialize<S: Serializer>(v: &DVector<f64>, s: S) -> Result<S::Ok, S::Error> {
        v.as_slice().serialize(s)
    }

    /// Deserializes a list.
    ///
    /// # Errors
    /// The deserializer's.
    pub fn deserialize<'de, D: Deserializer<'de>>(d: D) -> Result<DVector<f64>, D::Error> {
        Ok(DVector::from_vec(Vec::<f64>::deserialize(d)?))
    }
}

/// The rows of an n × m matrix given entry-wise.
pub(crate) fn rows(n: usize, m: usize, at: impl Fn(usize, usize) -> f64) -> Vec<Vec<f64>> {
    (0..n).map(|i| (0..m).map(|j| at(i, j)).collect()).collect()
}

#[cfg(test)]
mod tests {
    use nalgebra::{DMatrix, DVector};
    use serde::{Deserialize, Serialize};

    #[derive(Serialize, Deserialize, PartialEq, Debug)]
    struct Both {
        #[serde(with = "super::dmatrix")]
        m: DMatrix<f64>,
        #[serde(with = "super::dvector")]
        v: DVector<f64>,
    }

    #[test]
    fn matrices_are_row_major_lists_and_vectors_plain_lists() {
        let b = Both {
            m: DMatrix::from_row_slice(2, 3, &[1.0, 2.0, 3.0, 4.0, 5.0, 6.0]),
            v: DVector::from_vec(vec![7.0, 8.0]),
        };
        let text = serde_json::to_string(&b).unwrap();
        assert_eq!(text, r#"{"m":[[1.0,2.0,3.0],[4.0,5.0,6.0]],"v":[7.0,8.0]}"#);
        assert_eq!(serde_json::from_str::<Both>(&text).unwrap(), b);
    }
}
