// The papers' plots as the papers drew them, in a real browser: Peng et al.
// Figure 4 grouped by speed condition (constant fast, constant slow,
// adaptive) and environment, Figure 6 by environment with each adaptive
// condition's fast and slow steps, legends whose markers carry the series'
// colours, category labels (the long commands) that never overlap, and no
// questionnaire section for a study without questionnaire items. The plot
// data is blocks.csv's format (columns as the export names them).
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { execFileSync } from 'node:child_process';
import { join } from 'node:path';
import { freshDir, startServer, launchBrowser, clickerBinary } from './harness.js';

const password = 'a long enough password';

const environments = ['Move the blue chair to the purple room', 'Move the red bag to the blue room', 'Move to the yellow room'];
const speeds = ['constant 500 ms', 'constant 2000 ms', 'sigmoid 500-2000 ms [plain]', 'sigmoid 500-2000 ms [instructed]'];

// Two blocks per (speed, environment), blocks.csv's columns.
function blocks() {
  const columns = ['phase_type', 'condition', 'speed_condition', 'environment', 'trained', 'wall_time_to_optimal_us',
    'actions_to_optimal', 'explicit_feedback', 'explicit_feedback_fast', 'explicit_feedback_slow', 'fast_steps',
    'slow_steps', 'fast_below_ms'].map((name) => ({ name, type: 'text', unit: '' }));
  const rows = [];
  speeds.forEach((speed, s) => environments.forEach((env, e) => {
    for (let k = 0; k < 2; k += 1) {
      rows.push(['training', `cell ${k}`, speed, env, k, (10 + s + e) * 1e6, 20 + s + e + k, 5 + s, 2 + k, 3, 10, 10, 1250]);
    }
  }));
  return { columns, rows };
}

test('Figures 4 to 6: series by speed condition, legends in colour, labels apart', async () => {
  const dir = freshDir('plots');
  const db = join(dir, 'db.sqlite');
  execFileSync(clickerBinary, ['admin', 'add-user', 'alice', '--db', db], { input: `${password}\n` });
  const server = await startServer(dir, ['--study', join(process.env.CLICKER_SOURCE_DIR, 'studies', 'need-for-speed')]);
  const browser = await launchBrowser();
  try {
    const page = await (await browser.newContext({ viewport: { width: 1280, height: 900 } })).newPage();
    const errors = [];
    page.on('pageerror', (e) => errors.push(e.message));
    await page.goto(`${server.url}/researcher/`);
    await page.getByLabel('Name').fill('alice');
    await page.getByLabel('Password').fill(password);
    await page.getByRole('button', { name: 'Sign in' }).click();
    await page.waitForSelector('#study-select option[value="need-for-speed"]', { state: 'attached', timeout: 15000 });
    // The served need-for-speed: Peng et al.'s section only (its Likert items are attention checks).
    await page.waitForFunction(() => document.querySelectorAll('#plots section.paper').length > 0, null, { timeout: 15000 });
    const sections = await page.locator('#plots section.paper h3').allInnerTexts();
    assert.deepEqual(sections, ['A Need for Speed (Peng et al.): Figures 4 to 6']);

    const figures = await page.evaluate(async (data) => {
      const { paperSections } = await import('/researcher/paper_plots.js');
      const holder = document.createElement('div');
      holder.id = 'test-plots';
      document.body.append(holder);
      const { elements } = paperSections({ kinds: ['speed'], blocks: data });
      holder.append(...elements);
      await new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r)));
      const overlap = (a, b) => a.left < b.right - 0.5 && b.left < a.right - 0.5 && a.top < b.bottom - 0.5 && b.top < a.bottom - 0.5;
      return [...holder.querySelectorAll('figure')].map((fig) => {
        const labels = [...fig.querySelectorAll('.plot-category')].map((n) => n.getBoundingClientRect());
        const figBox = fig.getBoundingClientRect();
        const legend = [...fig.querySelectorAll('.u-legend tr.u-series')].slice(1); // the first row is the x series
        return {
          title: fig.querySelector('.u-title')?.textContent,
          series: legend.map((tr) => tr.querySelector('.u-label').textContent),
          markers: legend.map((tr) => getComputedStyle(tr.querySelector('.u-marker')).backgroundColor),
          categories: [...fig.querySelectorAll('.plot-category')].map((n) => n.textContent),
          overlapping: labels.some((a, i) => labels.some((b, j) => i < j && overlap(a, b))),
          inside: labels.every((r) => r.left >= figBox.left - 0.5 && r.right <= figBox.right + 0.5 && r.width > 20),
          xLabel: fig.querySelector('.plot-x-label')?.textContent,
        };
      });
    }, blocks());
    // 4a-4d, one Figure 5 per environment, Figure 6.
    assert.equal(figures.length, 4 + environments.length + 1);
    const sorted = [...speeds].sort((a, b) => a.localeCompare(b));
    for (const f of figures.slice(0, 4)) {
      assert.match(f.title, /^Figure 4/);
      assert.deepEqual(f.series, sorted, `${f.title}: one series per speed condition`);
      assert.deepEqual(f.categories, environments);
      assert.equal(f.xLabel, 'environment');
    }
    assert.deepEqual(figures[4].categories, ['accuracy', 'time', 'actions', 'feedback']);
    const six = figures[figures.length - 1];
    assert.match(six.title, /^Figure 6/);
    assert.deepEqual(six.categories, environments);
    assert.deepEqual(six.series, sorted.filter((s) => s.startsWith('sigmoid')).flatMap((s) => [`${s}, fast`, `${s}, slow`]));
    for (const f of figures) {
      assert.equal(f.overlapping, false, `${f.title}: category labels overlap`);
      assert.ok(f.inside, `${f.title}: a category label leaves its figure or has no room`);
      // A legend marker shows its series' colour, not an empty grey box.
      for (const colour of f.markers) {
        assert.match(colour, /^rgb\((31, 78, 158|163, 79, 0|46, 112, 49|106, 27, 154)\)$/, `${f.title}: marker ${colour}`);
      }
    }
    assert.deepEqual(errors, []);
  } finally {
    await browser.close();
    await server.stop();
  }
});
