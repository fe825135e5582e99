//! The workers: the renderer's one threading abstraction, with a single-thread fallback.

/// The one threading abstraction: a fixed number of workers, or a single thread (always on
/// targets without threads). Work items go one at a time to a thread pool kept for the whole
/// program ([`Workers::for_each`]).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Workers {
    threads: usize,
}

impl Workers {
    /// `threads` workers; 0 means one per available core.
    pub fn new(threads: usize) -> Self {
        let threads = if threads == 0 {
            std::thread::available_parallelism().map_or(1, std::num::NonZero::get)
        } else {
            threads
        };
        Self {
            threads: threads.clamp(1, 256),
        }
    }

    /// Everything on the calling thread.
    pub fn single() -> Self {
        Self { threads: 1 }
    }

    /// The number of workers.
    pub fn threads(&self) -> usize {
        self.threads
    }

    /// Calls `f` once for every item. With one worker (or one item) it runs on the calling
    /// thread; otherwise the items go one by one to a pool of `threads` threads that lives as
    /// long as the program (so the workers' caches and scratch buffers stay warm from frame to
    /// frame). If the pool cannot be started, the calling thread does the work.
    ///
    /// Without the `parallel` feature the calling thread does all the work.
    pub fn for_each<T: Send>(&self, items: &mut [T], f: impl Fn(&mut T) + Sync) {
        #[cfg(feature = "parallel")]
        {
            use rayon::prelude::*;
            if self.threads > 1
                && items.len() > 1
                && let Some(pool) = pool(self.threads)
            {
                let f = &f;
                pool.install(|| items.par_iter_mut().with_max_len(1).for_each(f));
                return;
            }
        }
        items.iter_mut().for_each(f);
    }
}

/// The thread pool with `threads` threads, started on first use.
#[cfg(feature = "parallel")]
fn pool(threads: usize) -> Option<std::sync::Arc<rayon::ThreadPool>> {
    use std::sync::Mutex;
    static POOLS: Mutex<Vec<(usize, std::sync::Arc<rayon::ThreadPool>)>> = Mutex::new(Vec::new());
    let mut pools = POOLS.lock().ok()?;
    if let Some((_, p)) = pools.iter().find(|(n, _)| *n == threads) {
        return Some(p.clone());
    }
    let p = std::sync::Arc::new(
        rayon::ThreadPoolBuilder::new()
            .num_threads(threads)
            .thread_name(|i| format!("cg-render-{i}"))
            .build()
            .ok()?,
    );
    pools.push((threads, p.clone()));
    Some(p)
}
