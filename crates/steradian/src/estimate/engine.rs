//! Deterministic, parallel, cancellable accumulation of Monte Carlo samples.
//!
//! Samples are processed in fixed chunks of [`CHUNK`] consecutive indices. Each chunk
//! gets its own [`Welford`] accumulator, and the chunks are merged in index order, so the
//! result does not depend on how many threads ran the chunks (or whether any did): a
//! given seed gives the same bits on 1 thread, on 16, and on wasm32 without threads.

use super::stats::Welford;
use crate::error::{Error, Result};
use std::sync::atomic::{AtomicBool, Ordering};

/// Number of consecutive sample indices per chunk.
pub const CHUNK: u64 = 1024;

/// Chunks handed to the thread pool at once (bounds memory for huge sample counts and
/// sets how often cancellation is checked).
const GROUP: u64 = 256;

/// Accumulates `sample(i)` for i in 0..n. `sample` returns `Some(value)` for a sample
/// and `None` for a sample whose pdf was zero (a counted zero contribution).
///
/// Runs on the rayon pool when the `parallel` feature is on (default), serially
/// otherwise; the result is bit-identical either way. `cancel`, when set, stops the work
/// at the next group of chunks.
///
/// # Errors
/// [`Error::Cancelled`] when `cancel` was set.
pub fn accumulate<F>(n: u64, sample: F, cancel: Option<&AtomicBool>) -> Result<Welford>
where
    F: Fn(u64) -> Option<f64> + Sync,
{
    let chunks = n.div_ceil(CHUNK);
    let mut total = Welford::new();
    let mut g = 0;
    while g < chunks {
        if cancel.is_some_and(|c| c.load(Ordering::Relaxed)) {
            return Err(Error::Cancelled);
        }
        let end = (g + GROUP).min(chunks);
        accumulate_range(&mut total, g * CHUNK, (end * CHUNK).min(n), &sample);
        g = end;
    }
    Ok(total)
}

/// Accumulates `sample(i)` for i in `start..end` (chunk-aligned: `start` must be a
/// multiple of [`CHUNK`]) into `acc`, chunk by chunk in index order, exactly as
/// [`accumulate`] would for those chunks. Time-sliced callers (the web app) use it to
/// spread one run over several frames and still get the same bits.
pub fn accumulate_range<F>(acc: &mut Welford, start: u64, end: u64, sample: &F)
where
    F: Fn(u64) -> Option<f64> + Sync,
{
    accumulate_chunks(acc, start, end, &|lo, hi| {
        let mut w = Welford::new();
        for i in lo..hi {
            match sample(i) {
                Some(x) => w.push(x),
                None => w.push_zero_pdf(),
            }
        }
        w
    });
}

/// Like [`accumulate_range`], with the work of one chunk given whole:
/// `chunk(lo, hi)` returns the accumulator of samples `lo..hi` (at most [`CHUNK`] of
/// them, `lo` a multiple of [`CHUNK`]), so that a caller can generate a chunk's points
/// sequentially. Chunks are merged in index order.
pub fn accumulate_chunks<F>(acc: &mut Welford, start: u64, end: u64, chunk: &F)
where
    F: Fn(u64, u64) -> Welford + Sync,
{
    debug_assert!(start.is_multiple_of(CHUNK), "chunk-aligned start");
    let first = start / CHUNK;
    let last = end.div_ceil(CHUNK);
    let run_chunk = |c: u64| chunk((c * CHUNK).max(start), ((c + 1) * CHUNK).min(end));
    #[cfg(feature = "parallel")]
    let parts: Vec<Welford> = {
        use rayon::prelude::*;
        (first..last).into_par_iter().map(run_chunk).collect()
    };
    #[cfg(not(feature = "parallel"))]
    let parts: Vec<Welford> = (first..last).map(run_chunk).collect();
    for w in &parts {
        acc.merge(w);
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn f(i: u64) -> Option<f64> {
        if i % 7 == 3 {
            None
        } else {
            Some(((i as f64) * 0.618_033_988_749).fract())
        }
    }

    #[test]
    fn chunked_result_equals_serial_welford_count_and_is_thread_independent() {
        let n = 10 * CHUNK + 17;
        let w = accumulate(n, f, None).unwrap();
        assert_eq!(w.count(), n, "every sample counted");
        assert_eq!(
            w.zero_pdf(),
            (0..n).filter(|i| i % 7 == 3).count() as u64,
            "zero pdfs"
        );
        let mut serial = Welford::new();
        for i in 0..n {
            match f(i) {
                Some(x) => serial.push(x),
                None => serial.push_zero_pdf(),
            }
        }
        assert!(
            (w.mean() - serial.mean()).abs() < 1e-14,
            "same mean as serial"
        );
        #[cfg(feature = "parallel")]
        {
            let one = rayon::ThreadPoolBuilder::new()
                .num_threads(1)
                .build()
                .unwrap()
                .install(|| accumulate(n, f, None).unwrap());
            let three = rayon::ThreadPoolBuilder::new()
                .num_threads(3)
                .build()
                .unwrap()
                .install(|| accumulate(n, f, None).unwrap());
            assert_eq!(
                one.mean().to_bits(),
                three.mean().to_bits(),
                "bit-identical mean"
            );
            assert_eq!(
                one.variance().to_bits(),
                w.variance().to_bits(),
                "bit-identical var"
            );
        }
    }

    #[test]
    fn cancellation_stops_with_an_error() {
        let stop = AtomicBool::new(true);
        assert_eq!(
            accumulate(1 << 20, f, Some(&stop)),
            Err(Error::Cancelled),
            "cancelled"
        );
    }

    #[test]
    fn range_pieces_give_the_same_bits_as_one_call() {
        let n = 5 * CHUNK + 3;
        let whole = accumulate(n, f, None).unwrap();
        let mut acc = Welford::new();
        accumulate_range(&mut acc, 0, 2 * CHUNK, &f);
        accumulate_range(&mut acc, 2 * CHUNK, n, &f);
        assert_eq!(acc.mean().to_bits(), whole.mean().to_bits(), "mean bits");
        assert_eq!(
            acc.variance().to_bits(),
            whole.variance().to_bits(),
            "variance bits"
        );
    }
}
