// The dashboard's summary statistics (web/researcher/stats.js), run in node:
// every expected value worked out by hand.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { join } from 'node:path';
import { pathToFileURL } from 'node:url';

const { meanSe, percentOfOptimum, groupBy, tableRows } = await import(
  pathToFileURL(join(process.env.CLICKER_SOURCE_DIR, 'web', 'researcher', 'stats.js')).href);

test('mean and standard error leave out missing values', () => {
  // 2, 4, 9: mean 5; sample variance ((9 + 1 + 16) / 2) = 13; se = sqrt(13 / 3).
  const s = meanSe([2, null, 4, undefined, 9]);
  assert.equal(s.n, 3);
  assert.equal(s.mean, 5);
  assert.ok(Math.abs(s.se - Math.sqrt(13 / 3)) < 1e-12);
  assert.deepEqual(meanSe([7]), { n: 1, mean: 7, se: null });
  assert.deepEqual(meanSe([null]), { n: 0, mean: null, se: null });
});

test('percentage of the optimum follows Peng et al. (Figure 5)', () => {
  // Smallest is best (time): best 10; 15 -> (1 - 5/10) * 100 = 50; 30 -> (1 - 20/10) * 100 = -100.
  assert.deepEqual(percentOfOptimum([10, 15, 30, null], false), [100, 50, -100, null]);
  // Largest is best (accuracy): best 0.8; 0.6 -> (1 - 0.2/0.8) * 100 = 75.
  const [best, other] = percentOfOptimum([0.8, 0.6], true);
  assert.equal(best, 100);
  assert.ok(Math.abs(other - 75) < 1e-9);
  assert.deepEqual(percentOfOptimum([null, null], true), [null, null]);
});

test('rows of an export table become objects, grouped in key order', () => {
  const rows = tableRows({ columns: [{ name: 'c' }, { name: 'v' }], rows: [['b', 1], ['a', 2], ['b', 3]] });
  assert.deepEqual(rows, [{ c: 'b', v: 1 }, { c: 'a', v: 2 }, { c: 'b', v: 3 }]);
  const groups = groupBy(rows, (r) => r.c);
  assert.deepEqual([...groups.keys()], ['a', 'b']);
  assert.deepEqual(groups.get('b').map((r) => r.v), [1, 3]);
});
