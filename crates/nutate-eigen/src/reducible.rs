//! The irreducible diagonal blocks of a matrix's sparsity pattern.
//!
//! Order the indices by the strongly connected components of the directed graph with an edge
//! i → j wherever A_ij ≠ 0, components in topological order: the permuted matrix is block
//! upper triangular, so the eigenvalues of A are exactly those of its diagonal blocks
//! A[S, S] (Golub & Van Loan, *Matrix Computations*, 4th ed., §7.1). LAPACK's `dgebal`
//! isolates the 1 × 1 blocks at the two ends this way; the components generalize it to
//! blocks of any order anywhere. A spacecraft's state matrix has such blocks: an appendage
//! mode whose class and symmetry do not couple with the rigid motion (the antisymmetric
//! twist and the symmetric lateral combinations of a symmetric pair of wings) is a 2 × 2
//! block of its own, a third of the states of the paper's satellite with many modes.

/// Scratch and result of [`Components::find`]: Tarjan's algorithm, iterative, with its
/// buffers kept between calls.
#[derive(Debug, Clone, Default)]
pub struct Components {
    index: Vec<usize>,
    low: Vec<usize>,
    on_stack: Vec<bool>,
    stack: Vec<usize>,
    call: Vec<(usize, usize)>,
    /// The indices of every component, component after component (each ascending).
    order: Vec<usize>,
    /// Where each component starts in `order` (and `order.len()` at the end).
    starts: Vec<usize>,
}

const UNSEEN: usize = usize::MAX;

impl Components {
    /// Empty scratch.
    #[must_use]
    pub fn new() -> Self {
        Self::default()
    }

    /// The strongly connected components of the graph on 0..n with edges i → j where
    /// `edge(i, j)`, in an order in which every edge between two components goes from a later
    /// one to an earlier one (Tarjan's output order). Returns their number.
    ///
    /// ```
    /// use nutate_eigen::Components;
    ///
    /// // 0 → 1 → 2 → 0 (a cycle), 2 → 3, 3 → 4 → 3 (a cycle), 5 alone.
    /// let edges = [(0, 1), (1, 2), (2, 0), (2, 3), (3, 4), (4, 3)];
    /// let mut c = Components::new();
    /// assert_eq!(c.find(6, |i, j| edges.contains(&(i, j))), 3);
    /// let mut all: Vec<Vec<usize>> = c.iter().map(<[usize]>::to_vec).collect();
    /// all.sort();
    /// assert_eq!(all, vec![vec![0, 1, 2], vec![3, 4], vec![5]]);
    /// ```
    pub fn find(&mut self, n: usize, edge: impl Fn(usize, usize) -> bool) -> usize {
        self.index.clear();
        self.index.resize(n, UNSEEN);
        self.low.clear();
        self.low.resize(n, 0);
        self.on_stack.clear();
        self.on_stack.resize(n, false);
        self.stack.clear();
        self.order.clear();
        self.starts.clear();
        let mut next = 0;
        for root in 0..n {
            if self.index[root] != UNSEEN {
                continue;
            }
            self.call.clear();
            self.call.push((root, 0));
            self.visit(root, &mut next);
            while let Some(&(v, j)) = self.call.last() {
                if let Some(w) = (j..n).find(|&w| edge(v, w)) {
                    if let Some(top) = self.call.last_mut() {
                        top.1 = w + 1;
                    }
                    if self.index[w] == UNSEEN {
                        self.visit(w, &mut next);
                        self.call.push((w, 0));
                    } else if self.on_stack[w] {
                        self.low[v] = self.low[v].min(self.index[w]);
                    }
                    continue;
                }
                self.call.pop();
                if let Some(&(u, _)) = self.call.last() {
                    self.low[u] = self.low[u].min(self.low[v]);
                }
                if self.low[v] == self.index[v] {
                    self.close(v);
                }
            }
        }
        self.starts.push(self.order.len());
        self.count()
    }

    fn visit(&mut self, v: usize, next: &mut usize) {
        self.index[v] = *next;
        self.low[v] = *next;
        *next += 1;
        self.stack.push(v);
        self.on_stack[v] = true;
    }

    /// Pops the component rooted at `v` into `order`.
    fn close(&mut self, v: usize) {
        let start = self.order.len();
        self.starts.push(start);
        while let Some(w) = self.stack.pop() {
            self.on_stack[w] = false;
            self.order.push(w);
            if w == v {
                break;
            }
        }
        self.order[start..].sort_unstable();
    }

    /// The number of components of the last [`find`](Self::find).
    #[must_use]
    pub fn count(&self) -> usize {
        self.starts.len().saturating_sub(1)
    }

    /// The components of the last [`find`](Self::find), each ascending.
    pub fn iter(&self) -> impl Iterator<Item = &[usize]> {
        self.starts.windows(2).map(|w| &self.order[w[0]..w[1]])
    }

    /// Whether the components are also unlinked (no edge between two of them, in either
    /// direction): the permuted matrix is then block diagonal, not only block triangular,
    /// and each block's eigenvectors are the whole matrix's.
    pub fn unlinked(&self, n: usize, edge: impl Fn(usize, usize) -> bool) -> bool {
        let mut of = vec![0usize; n];
        for (k, c) in self.iter().enumerate() {
            for &i in c {
                of[i] = k;
            }
        }
        (0..n).all(|i| (0..n).all(|j| of[i] == of[j] || !edge(i, j)))
    }
}

#[cfg(test)]
mod tests {
    use super::Components;

    /// Every edge between components goes from a later component to an earlier one, and the
    /// components partition the vertices.
    #[test]
    fn components_are_in_reverse_topological_order() {
        // 5 → 0 → 1 → 0, 1 → 2 → 3 → 2, 4 alone with a self-loop.
        let edges = [(5, 0), (0, 1), (1, 0), (1, 2), (2, 3), (3, 2), (4, 4)];
        let mut c = Components::new();
        assert_eq!(c.find(6, |i, j| edges.contains(&(i, j))), 4);
        let mut pos = [0; 6];
        let mut seen = Vec::new();
        for (k, comp) in c.iter().enumerate() {
            for &i in comp {
                pos[i] = k;
                seen.push(i);
            }
        }
        seen.sort_unstable();
        assert_eq!(seen, (0..6).collect::<Vec<_>>());
        for &(i, j) in &edges {
            assert!(pos[i] >= pos[j], "{i} → {j}");
        }
        assert!(!c.unlinked(6, |i, j| edges.contains(&(i, j))));
        // Scratch reuse: a second graph through the same buffers.
        assert_eq!(c.find(3, |i, j| i == j), 3);
        assert!(c.unlinked(3, |i, j| i == j));
    }
}
