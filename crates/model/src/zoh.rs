//! Exact zero-order-hold discretisation of the state space and a bounded cache of them.

use std::fmt;
use std::sync::{Arc, Mutex, PoisonError};

use seatvib_augmented_exp::hold_exponential;

use crate::linear::{mat_vec_sum, InputVec, Mat10, Mat10x3, Mat10x9, Vec10, N_INPUTS, N_STATES};

/// Size of the augmented matrix [[A, B], [0, 0]] whose exponential gives Ad and Bd.
const N_AUGMENTED: usize = N_STATES + N_INPUTS;

/// Number of seat displacements (xs, zs, thetas): the first three columns of B.
const N_SEAT_POSITIONS: usize = 3;

/// Size of the augmented matrix [[A, Bp, 0], [0, 0, I], [0, 0, 0]] whose exponential gives
/// the ramp response [`Zoh::ramp`] (Bp: the seat-displacement columns of B).
const N_RAMP_AUGMENTED: usize = N_STATES + 2 * N_SEAT_POSITIONS;

/// Exact zero-order-hold discretisation over one step h: `x(t+h) = ad x(t) + bd v`, exact for
/// `x' = A x + B v` with v held constant over the step.
///
/// Laid out for the step: `ad` first at a 16-byte boundary, so every 10-row column of `ad` and
/// `bd` (80 bytes) is 16-byte aligned and the SSE2 products read it straight from memory.
#[derive(Clone, Copy, PartialEq)]
#[repr(C, align(16))]
pub struct Zoh {
    /// State transition matrix Ad = exp(A h).
    pub ad: Mat10,
    /// Input matrix Bd = (integral over [0, h] of exp(A t) dt) B.
    pub bd: Mat10x9,
    /// Response to seat displacements that ramp over the step: the integral over [0, h] of
    /// exp(A (h - t)) Bp t dt, Bp the seat-displacement columns of B. With the seat at `p`
    /// at the start of the step and moving at the held velocity `r` (p(t) = p + r t),
    /// `ad x + bd [p; r; u] + ramp r` is the exact state at the end of the step (the plant's
    /// velocity mode, [`crate::SeatInput::Velocity`]).
    pub ramp: Mat10x3,
    /// The step size (s) this discretisation is for.
    pub h: f64,
}

impl fmt::Debug for Zoh {
    /// As derived, in the order h, ad, bd.
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.debug_struct("Zoh")
            .field("h", &self.h)
            .field("ad", &self.ad)
            .field("bd", &self.bd)
            .field("ramp", &self.ramp)
            .finish()
    }
}

impl Zoh {
    /// Discretises `x' = a x + b v` over step `h` as the matrix exponential of the 19x19
    /// augmented matrix [[a, b], [0, 0]] h = [[ad, bd], [0, I]].
    ///
    /// `h` should be finite; a non-finite `h` gives NaN matrices (no panic). `h = 0` gives
    /// the identity step. No heap allocation. [`Zoh::ramp`] comes from a second, separate
    /// exponential (16x16), so `ad` and `bd` are those of the 19x19 one alone.
    pub fn new(a: &Mat10, b: &Mat10x9, h: f64) -> Zoh {
        // A non-finite h, or parameters near f64::MAX that overflow a column sum (the
        // exponential's scaling loop would then not end), give NaN matrices: the guard is
        // seatvib_augmented_exp's. [[A, Bp, 0], [0, 0, I], [0, 0, 0]] h: its exponential's
        // top-right block is the integral over [0, h] of exp(A s) Bp (h - s) ds (finite when
        // the 19x19 one is: its columns are those of A h, of B h, or h).
        let bp: Mat10x3 = b
            .fixed_view::<N_STATES, N_SEAT_POSITIONS>(0, 0)
            .into_owned();
        let Some((exponential, ramp_exponential)) =
            hold_exponential::<N_STATES, N_INPUTS, N_AUGMENTED>(a, b, h, 0.0).and_then(|e| {
                hold_exponential::<N_STATES, N_SEAT_POSITIONS, N_RAMP_AUGMENTED>(a, &bp, h, h)
                    .map(|r| (e, r))
            })
        else {
            return Zoh {
                h,
                ad: Mat10::from_element(f64::NAN),
                bd: Mat10x9::from_element(f64::NAN),
                ramp: Mat10x3::from_element(f64::NAN),
            };
        };
        Zoh {
            h,
            ad: exponential
                .fixed_view::<N_STATES, N_STATES>(0, 0)
                .into_owned(),
            bd: exponential
                .fixed_view::<N_STATES, N_INPUTS>(0, N_STATES)
                .into_owned(),
            ramp: ramp_exponential
                .fixed_view::<N_STATES, N_SEAT_POSITIONS>(0, N_STATES + N_SEAT_POSITIONS)
                .into_owned(),
        }
    }

    /// One step: `ad x + bd v`.
    ///
    /// Bit-identical to nalgebra's `self.ad * x + self.bd * v` (each product accumulated column
    /// by column from the first, then the two summed), written out over the column-major
    /// storage so that it inlines and vectorises: this is the plant FMU's hot path.
    #[inline(always)]
    pub fn step(&self, x: &Vec10, v: &InputVec) -> Vec10 {
        let mut out = Vec10::zeros();
        mat_vec_sum::<N_STATES, N_STATES, N_STATES, N_INPUTS>(
            self.ad.as_slice(),
            x.as_slice(),
            self.bd.as_slice(),
            v.as_slice(),
            out.as_mut_slice(),
        );
        out
    }

    /// One step of the velocity mode: `ad x + bd v + ramp r`, `v` the input vector whose
    /// seat displacements are those at the start of the step and `r` = v[3..6] the held seat
    /// velocities (see [`Zoh::ramp`]).
    #[inline(always)]
    pub fn step_ramped(&self, x: &Vec10, v: &InputVec) -> Vec10 {
        let mut out = self.step(x, v);
        let ramp = self.ramp.as_slice();
        for j in 0..N_SEAT_POSITIONS {
            let r = v[N_SEAT_POSITIONS + j];
            for (o, c) in out
                .as_mut_slice()
                .iter_mut()
                .zip(&ramp[j * N_STATES..(j + 1) * N_STATES])
            {
                *o += c * r;
            }
        }
        out
    }
}

/// The discretisations of one (A, B) pair that every [`ZohCache`] over that pair shares: the
/// last [`SharedZohs::CAPACITY`] step sizes used, each computed once per process.
///
/// Entries are keyed by the exact bits of h, so an entry is a pure function of (A, B, h): which
/// cache asked first never changes a result. Behind a mutex, but only a cache's miss locks it.
#[derive(Debug)]
pub struct SharedZohs {
    /// The A the entries are computed for.
    a: Mat10,
    /// The B the entries are computed for.
    b: Mat10x9,
    /// (h, last use, discretisation), at most `CAPACITY` (allocated once).
    entries: Mutex<SharedEntries>,
    /// The identity step (h = 0) that fills the empty slots of every cache over this store.
    empty: Arc<Zoh>,
}

#[derive(Debug)]
struct SharedEntries {
    clock: u64,
    list: Vec<(u64, u64, Arc<Zoh>)>,
}

impl SharedZohs {
    /// Maximum number of step sizes kept per (A, B).
    pub const CAPACITY: usize = 32;

    /// An empty store for the system x' = a x + b v.
    pub fn new(a: &Mat10, b: &Mat10x9) -> Self {
        SharedZohs {
            a: *a,
            b: *b,
            entries: Mutex::new(SharedEntries {
                clock: 0,
                list: Vec::with_capacity(Self::CAPACITY),
            }),
            empty: Arc::new(Zoh {
                h: 0.0,
                ad: Mat10::identity(),
                bd: Mat10x9::zeros(),
                ramp: Mat10x3::zeros(),
            }),
        }
    }

    /// The discretisation over exactly `h`: a stored one, or computed and stored (evicting the
    /// least recently used when full). A non-finite `h` gives a NaN discretisation, not stored.
    pub fn get(&self, h: f64) -> Arc<Zoh> {
        if !h.is_finite() {
            return Arc::new(Zoh::new(&self.a, &self.b, h));
        }
        // The list stays consistent whatever a panicking holder did: take it even if poisoned.
        let mut entries = self.entries.lock().unwrap_or_else(PoisonError::into_inner);
        entries.clock += 1;
        let now = entries.clock;
        let bits = h.to_bits();
        if let Some(entry) = entries.list.iter_mut().find(|e| e.0 == bits) {
            entry.1 = now;
            return Arc::clone(&entry.2);
        }
        let zoh = Arc::new(Zoh::new(&self.a, &self.b, h));
        let entry = (bits, now, Arc::clone(&zoh));
        if entries.list.len() < Self::CAPACITY {
            entries.list.push(entry);
        } else if let Some(oldest) = entries.list.iter_mut().min_by_key(|e| e.1) {
            *oldest = entry;
        }
        zoh
    }

    /// Number of step sizes stored.
    pub fn len(&self) -> usize {
        self.entries
            .lock()
            .unwrap_or_else(PoisonError::into_inner)
            .list
            .len()
    }

    /// True if no step size is stored.
    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }
}

/// A small per-simulator cache of [`Zoh`] discretisations of one (A, B) pair, keyed by the step
/// size h, with least-recently-used eviction, in front of a [`SharedZohs`] store.
///
/// A hit costs a comparison and reads the shared entry: no lock, no allocation. A miss asks
/// the store (a mutex; the matrix exponential only if no cache over the same (A, B) used this
/// exact h recently). Simulators with bit-identical models share one store, so many instances
/// read one copy of the matrices instead of one each.
///
/// A step size within [`ZohCache::SAME_STEP_RELATIVE`] of one this cache stores reuses it:
/// masters that count time in integer nanoseconds (libcosim) pass h = t(n+1) - t(n), which
/// differs from step to step in the last bits; recomputing the matrix exponential for each
/// would cost ~1000 times a step, while the reused discretisation differs from the exact one
/// by about |A| |dh| (below 1e-14 relative for the seated-body model). The tolerance applies
/// to this cache's own entries only, so a simulator's results never depend on other ones.
#[derive(Clone, Debug)]
#[repr(C)]
pub struct ZohCache {
    /// Step size of each slot; NaN marks an empty slot (never equal to anything).
    steps: [f64; ZohCache::CAPACITY],
    /// Value of `clock` at each slot's last use.
    last_used: [u64; ZohCache::CAPACITY],
    /// Slot of the last hit: checked first, as masters mostly repeat the same h.
    last: usize,
    /// Use counter for the LRU order.
    clock: u64,
    /// The discretisations (an empty slot holds the identity step of h = 0, never returned).
    entries: [Arc<Zoh>; ZohCache::CAPACITY],
    /// Where misses go.
    store: Arc<SharedZohs>,
}

impl ZohCache {
    /// Maximum number of step sizes kept.
    pub const CAPACITY: usize = 8;

    /// Relative difference of step sizes treated as the same step (a few ulps of h).
    pub const SAME_STEP_RELATIVE: f64 = 1e-13;

    /// An empty cache for the system x' = a x + b v, with a store of its own.
    pub fn new(a: &Mat10, b: &Mat10x9) -> Self {
        Self::with_store(Arc::new(SharedZohs::new(a, b)))
    }

    /// An empty cache in front of a (possibly shared) store.
    pub fn with_store(store: Arc<SharedZohs>) -> Self {
        ZohCache {
            steps: [f64::NAN; ZohCache::CAPACITY],
            last_used: [0; ZohCache::CAPACITY],
            entries: std::array::from_fn(|_| Arc::clone(&store.empty)),
            last: 0,
            clock: 0,
            store,
        }
    }

    #[inline(always)]
    fn same_step(stored: f64, h: f64) -> bool {
        (stored - h).abs() <= Self::SAME_STEP_RELATIVE * h.abs()
    }

    /// The discretisation over `h`, fetched from the store on a miss (evicting the least
    /// recently used entry when full).
    #[inline(always)]
    pub fn get(&mut self, h: f64) -> &Zoh {
        self.clock += 1;
        let slot = if Self::same_step(self.steps[self.last], h) {
            self.last
        } else {
            self.lookup(h)
        };
        self.last = slot;
        self.last_used[slot] = self.clock;
        &self.entries[slot]
    }

    /// The slot for `h` when it is not the last one used: another hit, or a fetched entry.
    #[cold]
    #[inline(never)]
    fn lookup(&mut self, h: f64) -> usize {
        match self.steps.iter().position(|&s| Self::same_step(s, h)) {
            Some(hit) => hit,
            None => {
                let slot = self
                    .steps
                    .iter()
                    .position(|s| s.is_nan())
                    .unwrap_or_else(|| self.least_recently_used());
                self.entries[slot] = self.store.get(h);
                // A non-finite h gives a NaN discretisation that is never stored as a hit.
                self.steps[slot] = if h.is_finite() { h } else { f64::NAN };
                slot
            }
        }
    }

    /// Index of the slot used longest ago.
    fn least_recently_used(&self) -> usize {
        seatvib_augmented_exp::least_recently_used(&self.last_used)
    }

    /// Number of step sizes currently stored (at most [`ZohCache::CAPACITY`]).
    pub fn len(&self) -> usize {
        self.steps.iter().filter(|s| !s.is_nan()).count()
    }

    /// True if no step size is stored.
    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }

    /// Drops every stored discretisation from this cache (the store keeps its own).
    pub fn clear(&mut self) {
        self.steps = [f64::NAN; ZohCache::CAPACITY];
        self.last_used = [0; ZohCache::CAPACITY];
    }

    /// True if a discretisation for this `h` (within [`ZohCache::SAME_STEP_RELATIVE`]) is
    /// stored.
    pub fn contains(&self, h: f64) -> bool {
        self.steps.iter().any(|&s| Self::same_step(s, h))
    }

    /// The store this cache fetches from.
    pub fn store(&self) -> &Arc<SharedZohs> {
        &self.store
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::{LinearModel, Params};

    #[test]
    fn step_is_bit_identical_to_the_matrix_expression() {
        let model = LinearModel::new(&Params::DEFAULT).expect("valid");
        for (k, h) in [1e-4, 1e-3, 5e-3, 0.02].into_iter().enumerate() {
            let zoh = Zoh::new(&model.a, &model.b, h);
            let x = Vec10::from_fn(|i, _| ((i + k) as f64 * 0.37).sin() * 1e-2);
            let v = InputVec::from_fn(|i, _| ((i * 3 + k) as f64 * 0.53).cos());
            let got = zoh.step(&x, &v);
            let want = zoh.ad * x + zoh.bd * v;
            for i in 0..N_STATES {
                assert_eq!(got[i].to_bits(), want[i].to_bits(), "h {h}, row {i}");
            }
        }
    }

    #[test]
    fn columns_are_16_byte_aligned() {
        assert_eq!(std::mem::align_of::<Zoh>(), 16);
        let zoh = Zoh::new(&Mat10::zeros(), &Mat10x9::zeros(), 1e-3);
        assert_eq!(zoh.ad.as_slice().as_ptr() as usize % 16, 0);
        assert_eq!(zoh.bd.as_slice().as_ptr() as usize % 16, 0);
        assert!(format!("{zoh:?}").starts_with("Zoh { h: 0.001, ad: "));
    }

    /// The ramp block against its definition: the integral of exp(A (h - t)) Bp t over the
    /// step by composite Gauss-Legendre quadrature of the exponential (independent of the
    /// augmented-matrix construction), and the first-order behaviour ramp ~ Bp h^2 / 2.
    #[test]
    fn ramp_is_the_integral_of_the_ramp_response() {
        let model = LinearModel::new(&Params::DEFAULT).expect("valid");
        let h = 2e-3;
        let zoh = Zoh::new(&model.a, &model.b, h);
        let bp = model.b.fixed_view::<N_STATES, 3>(0, 0).into_owned();
        // 5-point Gauss-Legendre on 16 panels.
        let nodes = [
            (0.0, 128.0 / 225.0),
            (-0.538_469_310_105_683_1, 0.478_628_670_499_366_5),
            (0.538_469_310_105_683_1, 0.478_628_670_499_366_5),
            (-0.906_179_845_938_664, 0.236_926_885_056_189_1),
            (0.906_179_845_938_664, 0.236_926_885_056_189_1),
        ];
        let panels = 16;
        let width = h / panels as f64;
        let mut integral = Mat10x3::zeros();
        for p in 0..panels {
            let mid = (p as f64 + 0.5) * width;
            for (xi, w) in nodes {
                let t = mid + 0.5 * width * xi;
                integral += (model.a * (h - t)).exp() * bp * (t * w * 0.5 * width);
            }
        }
        let scale = integral.amax();
        assert!(
            (zoh.ramp - integral).amax() <= 1e-12 * scale,
            "{}",
            (zoh.ramp - integral).amax()
        );
        let leading = bp * (h * h / 2.0);
        assert!((zoh.ramp - leading).amax() <= 0.1 * leading.amax());
    }
}
