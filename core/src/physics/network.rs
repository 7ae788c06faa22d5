//! Sec. 7.12 in full: any network of masses, springs and dampers, its
//! natural frequencies and modes, and its steady response to a harmonic
//! force, Eq. (7.80) with damping:
//!
//!   M ÿ + B ẏ + K y = F sin Ωt,   F = F₀ e_a (the force on mass a).
//!
//! Each spring (damper) joins two masses i, j or a mass and the ground (0);
//! one of stiffness k adds k to K_ii and K_jj and −k to K_ij and K_ji, one to
//! the ground only k to K_ii (the assembly of (7.61)–(7.62) for any
//! topology). M = diag(mᵢ).
//!
//! **Modes.** K φ = ω² M φ. M is diagonal, so its Cholesky factor is
//! L = diag(√mᵢ); A = L⁻¹ K L⁻ᵀ is symmetric with the eigenvalues ω², and
//! φ = L⁻ᵀ u are the mass-normalised modes (φᵀ M φ = 1). Where every
//! mass-to-mass spring joins neighbours in the numbering (a chain), A is
//! tridiagonal and solved in O(n²) ([`symmetric_tridiagonal_eigen`]);
//! otherwise Householder reflections reduce it to tridiagonal form first,
//! A = Q T Qᵀ in (4/3) n³ operations ([`shifted::tridiagonal`]), and the
//! eigenvectors are Q times those of T. (nalgebra's `SymmetricEigen` does
//! the same with a QR sweep for the vectors: 2 KB more shipped, and 3× the
//! time of this for 200 masses.) A group of masses that no spring holds to
//! the ground moves as a rigid body: it has a mode with ω = 0 (φ equal on
//! its masses), set exactly.
//!
//! **Forced response.** With y = Im(X e^{iΩt}), (K − Ω² M + iΩ B) X = F;
//! mass i moves as |Xᵢ| sin(Ωt − φᵢ), lagging the force by
//! φᵢ = −arg Xᵢ ∈ [0, 2π) (for one mass the lag of (7.25) in [0, π]).
//! Three exact solvers, the cheapest that applies:
//! - no damping, or damping proportional to M and K (Rayleigh,
//!   B = αM + βK): the modes decouple, Xᵢ = Σⱼ φᵢⱼ φₐⱼ F₀ / (ωⱼ² − Ω² + iΩcⱼ)
//!   with cⱼ = φⱼᵀ B φⱼ = 2ζⱼωⱼ;
//! - a chain (K and B tridiagonal): a complex tridiagonal solve, O(n);
//! - otherwise the state-space form, reduced once to Hessenberg form and
//!   solved in O(n²) per frequency ([`ShiftedHessenberg`]). A dense complex
//!   LU (nalgebra's) at each of 400 frequencies would cost O(n³) each:
//!   106 ms for 50 masses natively, twice the budget of an edit; the tests
//!   check every solver against it.

use nalgebra::DMatrix;
use thiserror::Error;

use super::modes::mass_normalised_shape;
use super::{Fault, ParamError};
use crate::message::{display_as_message, message, Message, MessageArg};
use crate::numerics::shifted::{self, solve_tridiagonal, ShiftedHessenberg, C64};
use crate::numerics::tridiagonal::symmetric_tridiagonal_eigen;
use crate::units::{measure, parse_quantity, Quantity};

/// Largest network this calculator solves.
pub const MAX_MASSES: usize = 200;

/// Damping is taken as proportional when B − αM − βK is this small against B.
const PROPORTIONAL: f64 = 1e-9;

/// Errors of this module.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum NetworkError {
    Param(#[from] ParamError),
    NoMasses,
    TooMany {
        masses: usize,
    },
    /// An entry that is not `i-j:value`.
    Syntax {
        list: &'static str,
        entry: usize,
        text: String,
    },
    /// The value of an entry does not read (its reason inside).
    Value {
        list: &'static str,
        entry: usize,
        reason: Message,
    },
    NotPositive {
        list: &'static str,
        entry: usize,
    },
    Negative {
        list: &'static str,
        entry: usize,
    },
    UnknownMass {
        list: &'static str,
        entry: usize,
        mass: usize,
        masses: usize,
    },
    /// A spring or damper from a mass (or the ground, 0) to itself.
    SelfLink {
        list: &'static str,
        entry: usize,
        mass: usize,
    },
    /// Two entries join the same pair; they are not added up.
    Duplicate {
        list: &'static str,
        entry: usize,
        first: usize,
        i: usize,
        j: usize,
        total: f64,
        quantity: Quantity,
    },
    /// A mass that no spring holds.
    Unsprung {
        mass: usize,
    },
    /// The force acts on no mass.
    At {
        masses: usize,
    },
    /// An entry of the plotted masses that is not a mass number or a range.
    Plotted {
        text: String,
        masses: usize,
    },
    OutOfRange,
}

impl Fault for NetworkError {
    fn input(&self) -> Option<&'static str> {
        match self {
            NetworkError::Param(e) => Some(e.input()),
            NetworkError::NoMasses | NetworkError::TooMany { .. } => Some("masses"),
            NetworkError::Syntax { list, .. }
            | NetworkError::Value { list, .. }
            | NetworkError::NotPositive { list, .. }
            | NetworkError::Negative { list, .. }
            | NetworkError::UnknownMass { list, .. }
            | NetworkError::SelfLink { list, .. }
            | NetworkError::Duplicate { list, .. } => Some(list),
            NetworkError::Unsprung { .. } => Some("springs"),
            NetworkError::At { .. } => Some("at"),
            NetworkError::Plotted { .. } => Some("plotted"),
            NetworkError::OutOfRange => None,
        }
    }

    fn message(&self) -> Message {
        match self {
            NetworkError::Param(e) => e.message(),
            NetworkError::NoMasses => Message::key(key::NO_MASSES),
            NetworkError::TooMany { masses } => message!(key::TOO_MANY, *masses, MAX_MASSES),
            NetworkError::Syntax { entry, text, .. } => {
                message!(key::SYNTAX, *entry, text.clone())
            }
            NetworkError::Value { entry, reason, .. } => {
                message!(key::VALUE, *entry, MessageArg::sentence(reason.clone()))
            }
            NetworkError::NotPositive { entry, .. } => message!(key::NOT_POSITIVE, *entry),
            NetworkError::Negative { entry, .. } => message!(key::NEGATIVE, *entry),
            NetworkError::UnknownMass {
                entry,
                mass,
                masses,
                ..
            } => message!(key::UNKNOWN_MASS, *entry, *mass, *masses),
            NetworkError::SelfLink { entry, mass: 0, .. } => {
                message!(key::GROUND_TO_GROUND, *entry)
            }
            NetworkError::SelfLink { entry, mass, .. } => message!(key::SELF_LINK, *entry, *mass),
            NetworkError::Duplicate {
                entry,
                first,
                i,
                j,
                total,
                quantity,
                ..
            } => message!(
                key::DUPLICATE,
                *first,
                *entry,
                *i,
                *j,
                measure(*total, *quantity, quantity.si_unit().symbol)
            ),
            NetworkError::Unsprung { mass } => message!(key::UNSPRUNG, *mass),
            NetworkError::At { masses } => message!(key::AT, *masses),
            NetworkError::Plotted { text, masses } => message!(key::PLOTTED, text.clone(), *masses),
            NetworkError::OutOfRange => Message::key(crate::physics::key::OUT_OF_RANGE),
        }
    }
}

display_as_message!(NetworkError);

/// A spring or damper between masses `i` and `j` (numbered from 1; 0 is the
/// ground), `i < j` after [`parse_links`] (0 first), of value `value` (SI).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Link {
    pub i: usize,
    pub j: usize,
    pub value: f64,
}

/// A whole number as typed (`3`), or `None`.
fn whole(text: &str) -> Option<usize> {
    let text = text.trim();
    (!text.is_empty() && text.bytes().all(|b| b.is_ascii_digit()))
        .then(|| text.parse().ok())
        .flatten()
}

/// Reads the connections of list `list` (`0-1:1000 N/m, 1-2:500`, the form
/// of a link: `,` between entries, a decimal point; `;` separates too) among
/// `masses` masses: the two ends (`–` or `−` for `-` too) and the value, a
/// bare number in SI or with a unit of `quantity`. Empty entries are skipped
/// (a row just added); entries are numbered as the rows of the list. Values
/// of springs (`positive`) must be greater than zero, those of dampers may
/// be zero. Two entries that join the same pair are refused, not added up.
pub fn parse_links(
    text: &str,
    list: &'static str,
    quantity: Quantity,
    positive: bool,
    masses: usize,
) -> Result<Vec<Link>, NetworkError> {
    // Each link with the number of its entry, for the messages.
    let mut links: Vec<(usize, Link)> = Vec::new();
    for (n, raw) in text.split([',', ';']).enumerate() {
        let entry = n + 1;
        let raw = raw.trim();
        if raw.is_empty() {
            continue;
        }
        let syntax = || NetworkError::Syntax {
            list,
            entry,
            text: raw.to_string(),
        };
        let (ends, value) = raw.split_once(':').ok_or_else(syntax)?;
        let ends = ends.replace(['–', '−'], "-");
        let (a, b) = ends.split_once('-').ok_or_else(syntax)?;
        let (a, b) = (whole(a).ok_or_else(syntax)?, whole(b).ok_or_else(syntax)?);
        let value = parse_quantity(value, quantity, quantity.si_unit()).map_err(|e| {
            NetworkError::Value {
                list,
                entry,
                reason: e.message(),
            }
        })?;
        if positive && value <= 0.0 {
            return Err(NetworkError::NotPositive { list, entry });
        }
        if value < 0.0 {
            return Err(NetworkError::Negative { list, entry });
        }
        if let Some(&mass) = [a, b].iter().find(|&&m| m > masses) {
            return Err(NetworkError::UnknownMass {
                list,
                entry,
                mass,
                masses,
            });
        }
        if a == b {
            return Err(NetworkError::SelfLink {
                list,
                entry,
                mass: a,
            });
        }
        let link = Link {
            i: a.min(b),
            j: a.max(b),
            value,
        };
        if let Some((first, earlier)) = links.iter().find(|(_, l)| l.i == link.i && l.j == link.j) {
            return Err(NetworkError::Duplicate {
                list,
                entry,
                first: *first,
                i: link.i,
                j: link.j,
                total: earlier.value + link.value,
                quantity,
            });
        }
        links.push((entry, link));
    }
    Ok(links.into_iter().map(|(_, l)| l).collect())
}

/// A network: masses (kg) and the springs (N/m) and dampers (N·s/m) that
/// join them to each other and to the ground.
#[derive(Debug, Clone, PartialEq)]
pub struct Network {
    pub masses: Vec<f64>,
    pub springs: Vec<Link>,
    pub dampers: Vec<Link>,
}

/// How the damping of a network decouples (or not) in its modes.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Damping {
    /// No dampers.
    None,
    /// B = αM + βK (Rayleigh): α in 1/s, β in s; ζⱼ = α/(2ωⱼ) + βωⱼ/2.
    Rayleigh { alpha: f64, beta: f64 },
    /// B is not a combination of M and K: the modes do not decouple.
    NotProportional,
}

/// Natural frequencies (ascending) and mass-normalised modes.
#[derive(Debug, Clone, PartialEq)]
pub struct NetworkModes {
    /// ωⱼ, rad/s, ascending; the rigid-body modes first, with ω = 0 exactly.
    pub omegas: Vec<f64>,
    /// φⱼ with φⱼᵀ M φⱼ = 1 (kg^(−1/2)), largest component positive;
    /// `shapes[j][i]` is mass i in mode j.
    pub shapes: Vec<Vec<f64>>,
    /// Rigid-body modes: groups of masses that no spring holds to the ground.
    pub rigid: usize,
    /// Solved as a tridiagonal matrix (a chain in the numbering).
    pub tridiagonal: bool,
}

impl NetworkModes {
    /// Mode j scaled to max |component| = 1 (decision D10).
    pub fn unit_shape(&self, j: usize) -> Vec<f64> {
        let s = &self.shapes[j];
        let max = s.iter().fold(0.0f64, |a, v| a.max(v.abs()));
        s.iter().map(|v| v / max).collect()
    }
}

impl Network {
    /// Reads and checks a network: masses `masses` (positive), springs and
    /// dampers as typed in their lists ([`parse_links`]).
    pub fn parse(masses: &[f64], springs: &str, dampers: &str) -> Result<Network, NetworkError> {
        let n = masses.len();
        if n == 0 {
            return Err(NetworkError::NoMasses);
        }
        if n > MAX_MASSES {
            return Err(NetworkError::TooMany { masses: n });
        }
        if masses.iter().any(|m| !(m.is_finite() && *m > 0.0)) {
            return Err(NetworkError::OutOfRange);
        }
        let spring_links = parse_links(springs, "springs", Quantity::Stiffness, true, n)?;
        let damper_links = parse_links(dampers, "dampers", Quantity::Damping, false, n)?;
        let mut sprung = vec![false; n + 1];
        for l in &spring_links {
            sprung[l.i] = true;
            sprung[l.j] = true;
        }
        if let Some(mass) = (1..=n).find(|&i| !sprung[i]) {
            return Err(NetworkError::Unsprung { mass });
        }
        Ok(Network {
            masses: masses.to_vec(),
            springs: spring_links,
            dampers: damper_links,
        })
    }

    pub fn len(&self) -> usize {
        self.masses.len()
    }

    pub fn is_empty(&self) -> bool {
        self.masses.is_empty()
    }

    /// The matrix of `links` (K of the springs, B of the dampers).
    pub fn matrix(&self, links: &[Link]) -> DMatrix<f64> {
        let n = self.len();
        let mut a = DMatrix::zeros(n, n);
        for l in links {
            let j = l.j - 1;
            a[(j, j)] += l.value;
            if l.i > 0 {
                let i = l.i - 1;
                a[(i, i)] += l.value;
                a[(i, j)] -= l.value;
                a[(j, i)] -= l.value;
            }
        }
        a
    }

    /// Every mass-to-mass link of `links` joins neighbours in the numbering.
    fn banded(links: &[Link]) -> bool {
        links.iter().all(|l| l.i == 0 || l.j == l.i + 1)
    }

    /// The groups of masses joined by springs (a label per mass) and
    /// whether each group has a spring to the ground.
    fn groups(&self) -> (Vec<usize>, Vec<bool>) {
        let n = self.len();
        let mut label: Vec<usize> = (0..n).collect();
        fn root(label: &mut [usize], mut i: usize) -> usize {
            while label[i] != i {
                label[i] = label[label[i]];
                i = label[i];
            }
            i
        }
        for l in self.springs.iter().filter(|l| l.i > 0) {
            let (a, b) = (root(&mut label, l.i - 1), root(&mut label, l.j - 1));
            label[a.max(b)] = a.min(b);
        }
        let roots: Vec<usize> = (0..n).map(|i| root(&mut label, i)).collect();
        let mut grounded = vec![false; n];
        for l in self.springs.iter().filter(|l| l.i == 0) {
            grounded[roots[l.j - 1]] = true;
        }
        (roots, grounded)
    }

    /// Natural frequencies and modes, Sec. 7.12 (see the module's text).
    pub fn modes(&self) -> Result<NetworkModes, NetworkError> {
        let n = self.len();
        let k = self.matrix(&self.springs);
        let inv_sqrt_m: Vec<f64> = self.masses.iter().map(|m| 1.0 / m.sqrt()).collect();
        let a = DMatrix::from_fn(n, n, |i, j| k[(i, j)] * inv_sqrt_m[i] * inv_sqrt_m[j]);
        if a.iter().any(|v| !v.is_finite()) {
            return Err(NetworkError::OutOfRange);
        }
        let tridiagonal = Network::banded(&self.springs);
        let (values, vectors) = if tridiagonal {
            let diag: Vec<f64> = (0..n).map(|i| a[(i, i)]).collect();
            let off: Vec<f64> = (0..n - 1).map(|i| a[(i, i + 1)]).collect();
            let eig =
                symmetric_tridiagonal_eigen(&diag, &off).map_err(|_| NetworkError::OutOfRange)?;
            (eig.values, eig.vectors)
        } else {
            // Householder to tridiagonal, A = Q T Qᵀ, then the same solver:
            // the eigenvectors of A are Q times those of T.
            let (q, diag, off) = shifted::tridiagonal(a);
            let eig =
                symmetric_tridiagonal_eigen(&diag, &off).map_err(|_| NetworkError::OutOfRange)?;
            (eig.values, q * eig.vectors)
        };
        // The rigid-body modes, exactly: one per group of masses held to the
        // ground by no spring, equal on its masses (K φ = 0), mass-normalised.
        // They are the lowest eigenvalues (K is positive semi-definite), and
        // M-orthogonal to the others (1ᵀM φ = 1ᵀKφ/ω² = 0).
        let (roots, grounded) = self.groups();
        let free: Vec<usize> = (0..n).filter(|&g| roots[g] == g && !grounded[g]).collect();
        let rigid = free.len();
        let mut omegas = Vec::with_capacity(n);
        let mut shapes = Vec::with_capacity(n);
        for &g in &free {
            let total: f64 = (0..n)
                .filter(|&i| roots[i] == g)
                .map(|i| self.masses[i])
                .sum();
            omegas.push(0.0);
            shapes.push(
                (0..n)
                    .map(|i| {
                        if roots[i] == g {
                            1.0 / total.sqrt()
                        } else {
                            0.0
                        }
                    })
                    .collect(),
            );
        }
        for (j, lambda) in values.iter().enumerate().skip(rigid) {
            omegas.push(lambda.max(0.0).sqrt());
            shapes.push(mass_normalised_shape(&vectors, j, &inv_sqrt_m));
        }
        if omegas
            .iter()
            .chain(shapes.iter().flatten())
            .any(|v| !v.is_finite())
        {
            return Err(NetworkError::OutOfRange);
        }
        Ok(NetworkModes {
            omegas,
            shapes,
            rigid,
            tridiagonal,
        })
    }

    /// Whether the damping is none, Rayleigh-proportional (with α, β) or
    /// not proportional: B is fitted by αM + βK in least squares (over the
    /// matrix entries) and proportional if the rest is negligible.
    pub fn damping(&self) -> Damping {
        if self.dampers.iter().all(|d| d.value == 0.0) {
            return Damping::None;
        }
        let k = self.matrix(&self.springs);
        let b = self.matrix(&self.dampers);
        let m = &self.masses;
        let dot = |x: &DMatrix<f64>, y: &DMatrix<f64>| x.dot(y);
        let diag_dot = |x: &DMatrix<f64>| (0..m.len()).map(|i| m[i] * x[(i, i)]).sum::<f64>();
        let (mm, mk, kk) = (
            m.iter().map(|v| v * v).sum::<f64>(),
            diag_dot(&k),
            dot(&k, &k),
        );
        let (mb, kb) = (diag_dot(&b), dot(&k, &b));
        let det = mm * kk - mk * mk;
        let (alpha, beta) = if det > 1e-12 * mm * kk {
            ((mb * kk - kb * mk) / det, (kb * mm - mb * mk) / det)
        } else {
            // K is a multiple of M (one mass, or all alike): B = βK says it.
            (0.0, kb / kk)
        };
        let rest = DMatrix::from_fn(m.len(), m.len(), |i, j| {
            b[(i, j)] - beta * k[(i, j)] - if i == j { alpha * m[i] } else { 0.0 }
        });
        if rest.norm() <= PROPORTIONAL * b.norm() {
            Damping::Rayleigh { alpha, beta }
        } else {
            Damping::NotProportional
        }
    }

    /// The modal damping cⱼ = φⱼᵀ B φⱼ (1/s; 2ζⱼωⱼ where the damping is proportional).
    pub fn modal_damping(&self, modes: &NetworkModes) -> Vec<f64> {
        let b = self.matrix(&self.dampers);
        modes
            .shapes
            .iter()
            .map(|phi| {
                let v = nalgebra::DVector::from_column_slice(phi);
                v.dot(&(&b * &v))
            })
            .collect()
    }

    /// The steady response to F₀ sin Ωt on mass `at` (from 1), prepared for
    /// many frequencies ([`Response::at`]).
    pub fn response(&self, modes: &NetworkModes, at: usize, f0: f64) -> Response {
        let a = at - 1;
        let solver = match self.damping() {
            Damping::None | Damping::Rayleigh { .. } => Solver::Modal {
                modes: modes
                    .shapes
                    .iter()
                    .zip(self.modal_damping(modes))
                    .zip(&modes.omegas)
                    .map(|((phi, c), w)| Mode {
                        omega2: w * w,
                        c,
                        // A force at a node does not drive the mode (the
                        // rounding of the eigensolver is no drive).
                        gains: if drives(phi, a) {
                            phi.iter().map(|p| p * phi[a] * f0).collect()
                        } else {
                            vec![0.0; phi.len()]
                        },
                    })
                    .collect(),
            },
            Damping::NotProportional
                if Network::banded(&self.springs) && Network::banded(&self.dampers) =>
            {
                let k = self.matrix(&self.springs);
                let b = self.matrix(&self.dampers);
                let n = self.len();
                Solver::Chain {
                    k_diag: (0..n).map(|i| k[(i, i)]).collect(),
                    k_off: (0..n - 1).map(|i| k[(i, i + 1)]).collect(),
                    b_diag: (0..n).map(|i| b[(i, i)]).collect(),
                    b_off: (0..n - 1).map(|i| b[(i, i + 1)]).collect(),
                    masses: self.masses.clone(),
                    at: a,
                    f0,
                }
            }
            Damping::NotProportional => self.state_space(modes, a, f0),
        };
        Response { solver }
    }

    /// The state-space solver: with u = L y (L = diag √m) and a frequency
    /// scale s (the highest ω), z = (s u, u̇) obeys ż = S z + g with
    /// S = [[0, s I], [−A_K/s, −A_B]], A_K = L⁻¹KL⁻¹, A_B = L⁻¹BL⁻¹,
    /// g = (0, L⁻¹F); the steady state solves (iΩ I − S) Z = g and
    /// yᵢ = Zᵢ/(s √mᵢ). The scale keeps both blocks of S near s in size.
    fn state_space(&self, modes: &NetworkModes, a: usize, f0: f64) -> Solver {
        let n = self.len();
        let k = self.matrix(&self.springs);
        let b = self.matrix(&self.dampers);
        let s = modes
            .omegas
            .last()
            .copied()
            .unwrap_or(1.0)
            .max(f64::MIN_POSITIVE);
        let root: Vec<f64> = self.masses.iter().map(|m| m.sqrt()).collect();
        let state = DMatrix::from_fn(2 * n, 2 * n, |r, c| match (r < n, c < n) {
            (true, true) => 0.0,
            (true, false) => {
                if c - n == r {
                    s
                } else {
                    0.0
                }
            }
            (false, true) => -k[(r - n, c)] / (root[r - n] * root[c] * s),
            (false, false) => -b[(r - n, c - n)] / (root[r - n] * root[c - n]),
        });
        let solver = ShiftedHessenberg::new(state);
        let mut g = vec![0.0; 2 * n];
        g[n + a] = f0 / root[a];
        let rhs = solver.project(&g);
        let rows = (0..n)
            .map(|i| {
                let scale = 1.0 / (s * root[i]);
                solver.q_row(i).iter().map(|q| q * scale).collect()
            })
            .collect();
        Solver::StateSpace { solver, rhs, rows }
    }
}

/// One mode of the modal sum: ωⱼ², cⱼ, and φᵢⱼ φₐⱼ F₀ for each mass i.
#[derive(Debug, Clone)]
struct Mode {
    omega2: f64,
    c: f64,
    gains: Vec<f64>,
}

#[derive(Debug, Clone)]
enum Solver {
    Modal {
        modes: Vec<Mode>,
    },
    Chain {
        k_diag: Vec<f64>,
        k_off: Vec<f64>,
        b_diag: Vec<f64>,
        b_off: Vec<f64>,
        masses: Vec<f64>,
        at: usize,
        f0: f64,
    },
    StateSpace {
        solver: ShiftedHessenberg,
        rhs: Vec<f64>,
        /// The rows of Q that give the masses, scaled to displacements.
        rows: Vec<Vec<f64>>,
    },
}

/// The steady response of a network, ready for many frequencies.
#[derive(Debug, Clone)]
pub struct Response {
    solver: Solver,
}

impl Response {
    /// Which of the three solvers of the module's text works here.
    pub fn method(&self) -> Method {
        match self.solver {
            Solver::Modal { .. } => Method::Modal,
            Solver::Chain { .. } => Method::Chain,
            Solver::StateSpace { .. } => Method::StateSpace,
        }
    }

    /// The complex amplitudes Xᵢ (m) of the masses `masses` (from 0) at
    /// Ω (rad/s); `None` where there is no steady state (Ω at an undamped
    /// natural frequency, or Ω = 0 for a network free to move).
    pub fn at(&self, omega: f64, masses: &[usize]) -> Option<Vec<C64>> {
        let zero = C64::new(0.0, 0.0);
        let x = match &self.solver {
            Solver::Modal { modes } => {
                let mut x = vec![zero; masses.len()];
                for mode in modes {
                    let d = C64::new(mode.omega2 - omega * omega, omega * mode.c);
                    if d == zero {
                        if masses.iter().all(|&i| mode.gains[i] == 0.0) {
                            continue;
                        }
                        return None;
                    }
                    let inv = d.inv();
                    for (x, &i) in x.iter_mut().zip(masses) {
                        *x += inv * mode.gains[i];
                    }
                }
                x
            }
            Solver::Chain {
                k_diag,
                k_off,
                b_diag,
                b_off,
                masses: m,
                at,
                f0,
            } => {
                let w2 = omega * omega;
                let diag: Vec<C64> = k_diag
                    .iter()
                    .zip(b_diag)
                    .zip(m)
                    .map(|((k, b), m)| C64::new(k - w2 * m, omega * b))
                    .collect();
                let off: Vec<C64> = k_off
                    .iter()
                    .zip(b_off)
                    .map(|(k, b)| C64::new(*k, omega * b))
                    .collect();
                let mut f = vec![zero; diag.len()];
                f[*at] = C64::new(*f0, 0.0);
                let x = solve_tridiagonal(&off, &diag, &off, &f)?;
                masses.iter().map(|&i| x[i]).collect()
            }
            Solver::StateSpace { solver, rhs, rows } => {
                let w = solver.solve_projected(C64::new(0.0, omega), rhs)?;
                masses
                    .iter()
                    .map(|&i| rows[i].iter().zip(&w).map(|(q, w)| w * q).sum())
                    .collect()
            }
        };
        x.iter()
            .all(|v| v.re.is_finite() && v.im.is_finite())
            .then_some(x)
    }
}

/// The solver of a [`Response`].
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Method {
    /// The sum over the modes (no damping, or Rayleigh damping).
    Modal,
    /// A tridiagonal solve (a chain with dampers not proportional).
    Chain,
    /// The state-space form reduced to Hessenberg form.
    StateSpace,
}

/// Whether a force on mass `a` (from 0) drives the mode `phi`: it is not at
/// a node, |φₐ| > 10⁻⁹ of the largest component.
pub fn drives(phi: &[f64], a: usize) -> bool {
    let largest = phi.iter().fold(0.0f64, |m, v| m.max(v.abs()));
    phi[a].abs() > 1e-9 * largest
}

/// The lag of a motion X sin-wise behind the force, −arg X in [0, 2π).
pub fn lag(x: C64) -> f64 {
    let lag = (-x.im.atan2(x.re)).rem_euclid(std::f64::consts::TAU);
    // The rounding of rem_euclid can give 2π itself for a tiny negative
    // angle; + 0.0 writes −0 as 0.
    if lag >= std::f64::consts::TAU {
        0.0
    } else {
        lag + 0.0
    }
}

/// The masses to plot, from a list of mass numbers and ranges (`1, 3-5`;
/// `,` or `;` between entries), as indices from 0; empty text: `None`.
pub fn parse_plotted(text: &str, masses: usize) -> Result<Option<Vec<usize>>, NetworkError> {
    let mut out: Vec<usize> = Vec::new();
    for raw in text
        .split([',', ';'])
        .map(str::trim)
        .filter(|e| !e.is_empty())
    {
        let bad = || NetworkError::Plotted {
            text: raw.to_string(),
            masses,
        };
        let normalised = raw.replace(['–', '−'], "-");
        let (from, to) = match normalised.split_once('-') {
            Some((a, b)) => (whole(a).ok_or_else(bad)?, whole(b).ok_or_else(bad)?),
            None => {
                let i = whole(&normalised).ok_or_else(bad)?;
                (i, i)
            }
        };
        if from == 0 || to > masses || from > to {
            return Err(bad());
        }
        for i in from - 1..to {
            if !out.contains(&i) {
                out.push(i);
            }
        }
    }
    Ok((!out.is_empty()).then_some(out))
}

/// The mass the force acts on: a whole number from 1 to `masses`.
pub fn force_mass(at: f64, masses: usize) -> Result<usize, NetworkError> {
    if at.fract() == 0.0 && at >= 1.0 && at <= masses as f64 {
        Ok(at as usize)
    } else {
        Err(NetworkError::At { masses })
    }
}

/// The keys of the language tables that this module's texts use.
pub(crate) mod key {
    crate::keys! {
        AT = "error.network.at",
        DUPLICATE = "error.network.duplicate",
        GROUND_TO_GROUND = "error.network.ground_to_ground",
        NEGATIVE = "error.network.negative",
        NOT_POSITIVE = "error.network.not_positive",
        NO_MASSES = "error.network.no_masses",
        PLOTTED = "error.network.plotted",
        SELF_LINK = "error.network.self_link",
        SYNTAX = "error.network.syntax",
        TOO_MANY = "error.network.too_many",
        UNKNOWN_MASS = "error.network.unknown_mass",
        UNSPRUNG = "error.network.unsprung",
        VALUE = "error.network.value",
    }
}
