//! Stable counting sort by small integer keys, the shape of every compressed-column build.

/// Counting sort of the items `0..len` by `key(i) < n`, stable: the start of each key's run
/// (`n + 1` pointers) and `item(i)` of the items key by key, in their original order within
/// a key.
pub fn bucket<T: Copy + Default>(
    n: usize,
    len: usize,
    key: impl Fn(usize) -> usize,
    item: impl Fn(usize) -> T,
) -> (Vec<usize>, Vec<T>) {
    let mut ptr = vec![0usize; n + 1];
    for i in 0..len {
        ptr[key(i) + 1] += 1;
    }
    for k in 0..n {
        ptr[k + 1] += ptr[k];
    }
    let mut fill = ptr.clone();
    let mut items = vec![T::default(); len];
    for i in 0..len {
        let k = key(i);
        items[fill[k]] = item(i);
        fill[k] += 1;
    }
    (ptr, items)
}
