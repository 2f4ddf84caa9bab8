// Grouping and summary statistics for the plots (the per-block numbers come
// from blocks.csv as the server exports it; only averaging happens here).

// Rows of an export table ({columns, rows}) as objects keyed by column name.
export function tableRows(table) {
  if (!table) return [];
  const names = table.columns.map((c) => c.name);
  return table.rows.map((r) => Object.fromEntries(names.map((n, i) => [n, r[i]])));
}

export function groupBy(rows, key) {
  const groups = new Map();
  for (const row of rows) {
    const k = key(row);
    if (!groups.has(k)) groups.set(k, []);
    groups.get(k).push(row);
  }
  return new Map([...groups.entries()].sort(([a], [b]) => String(a).localeCompare(String(b))));
}

// Mean and standard error of the mean of the numbers among `values`
// (null and undefined left out); se is null below two values.
export function meanSe(values) {
  const xs = values.filter((v) => typeof v === 'number' && Number.isFinite(v));
  const n = xs.length;
  if (n === 0) return { n, mean: null, se: null };
  const mean = xs.reduce((a, b) => a + b, 0) / n;
  if (n < 2) return { n, mean, se: null };
  const variance = xs.reduce((a, b) => a + (b - mean) ** 2, 0) / (n - 1);
  return { n, mean, se: Math.sqrt(variance / n) };
}

// Peng et al. 2016, Figure 5: a condition's value as a percentage of the
// best condition's value Vo: (1 - (Vc - Vo) / Vo) x 100 when the smallest
// value is best, (1 - (Vo - Vc) / Vo) x 100 when the largest is.
export function percentOfOptimum(values, largestIsBest) {
  const known = values.filter((v) => typeof v === 'number');
  if (known.length === 0) return values.map(() => null);
  const best = largestIsBest ? Math.max(...known) : Math.min(...known);
  if (best === 0) return values.map((v) => (v === null ? null : v === best ? 100 : null));
  return values.map((v) => {
    if (v === null) return null;
    return largestIsBest ? (1 - (best - v) / best) * 100 : (1 - (v - best) / best) * 100;
  });
}
