// The papers' figures and tables from the dashboard's plot data
// (/api/researcher/plots): blocks.csv rows as the export writes them, the
// strategy switches, the action-assignment counts and the Likert answers.
// Which sections appear follows the study's `kinds` (server/researcher/plot_data.hpp).
import { el, dataTable, formatNumber } from './dom.js';
import { figure } from './plots.js';
import { tableRows, groupBy, meanSe, percentOfOptimum } from './stats.js';

const strategies = ['R+/P+', 'R+/P-', 'R-/P+', 'R-/P-'];
const orBlank = (v) => (v === null || v === undefined || v === '' ? 'none' : v);

// Children are nodes or figures ({element, plot}); the plots are collected
// so the next render can destroy them.
function section(plots, title, ...children) {
  const node = el('section', { class: 'paper' }, el('h3', {}, title));
  for (const child of children) {
    if (child.plot) plots.push(child.plot);
    node.append(child.element ?? child);
  }
  return node;
}

// Peng et al. group by the speed a dog ran at (constant fast, constant slow,
// adaptive), not by counterbalancing cell: each cell mixes a constant and an
// adaptive dog. blocks.csv's speed_condition is that speed.
const speedOf = (b) => orBlank(b.speed_condition ?? b.condition);
const isAdaptive = (b) => !String(b.speed_condition ?? '').startsWith('constant');

// One grouped series per speed condition over the environments.
function byEnvironmentAndCondition(blocks, value, scale = 1) {
  const environments = [...groupBy(blocks, (b) => orBlank(b.environment)).keys()];
  const conditions = [...groupBy(blocks, speedOf).keys()];
  const series = conditions.map((condition) => {
    const stats = environments.map((env) => meanSe(blocks
      .filter((b) => orBlank(b.environment) === env && speedOf(b) === condition)
      .map(value)));
    return {
      label: condition,
      values: stats.map((s) => (s.mean === null ? null : s.mean * scale)),
      errors: stats.map((s) => (s.se === null ? null : s.se * scale)),
      counts: stats.map((s) => s.n),
    };
  });
  return { environments, conditions, series };
}

function speedFigures(blocks) {
  if (blocks.length === 0) return [el('p', { class: 'note' }, 'No training block has been recorded yet.')];
  const out = [];
  // [title, y label, value, scale, largest is best, short name for Figure 5]
  const panels = [
    ['Figure 4a: training accuracy', 'blocks trained (%)', (b) => (b.trained === null ? null : b.trained), 100, true, 'accuracy'],
    ['Figure 4b: wall time to the first optimal policy', 'time (s)',
      (b) => (b.wall_time_to_optimal_us === null ? null : b.wall_time_to_optimal_us / 1e6), 1, false, 'time'],
    ['Figure 4c: actions to the first optimal policy', 'actions', (b) => b.actions_to_optimal, 1, false, 'actions'],
    ['Figure 4d: explicit feedback', 'steps with feedback', (b) => b.explicit_feedback, 1, true, 'feedback'],
  ];
  const means = {};
  let grouping = null;
  for (const [title, yLabel, value, scale, largestIsBest, short] of panels) {
    grouping = byEnvironmentAndCondition(blocks, value, scale);
    means[short] = { series: grouping.series, largestIsBest };
    const percent = scale === 100 ? { yMin: -5, yMax: 105 } : {}; // a share keeps its full 0-100% axis
    out.push(figure({
      ...percent, title, yLabel, xLabel: 'environment', categories: grouping.environments, series: grouping.series, kind: 'dots',
      caption: `${title}: mean per environment and speed condition, error bars one standard error; n = blocks.`,
    }));
  }
  // Figure 5, per environment: each metric's condition means as a percentage of the best one.
  grouping.environments.forEach((env, e) => {
    const metrics = Object.keys(means);
    const series = grouping.conditions.map((condition, c) => ({
      label: condition,
      values: metrics.map((m) => percentOfOptimum(means[m].series.map((s) => s.values[e]), means[m].largestIsBest)[c]),
    }));
    out.push(figure({
      title: `Figure 5: percentage of the optimal value (${env})`,
      yLabel: '% of the best condition', xLabel: 'metric',
      categories: metrics, series, kind: 'bars',
      caption: 'The best condition per metric is 100% (largest accuracy and feedback, smallest time and actions).',
    }));
  });
  // Figure 6: explicit feedback per step while the adaptive agent moved fast
  // or slowly, with and without the speed instructions, per environment.
  const adaptive = blocks.filter(isAdaptive);
  if (adaptive.length === 0) return out;
  const environments = [...groupBy(adaptive, (b) => orBlank(b.environment)).keys()];
  const threshold = adaptive.find((b) => b.fast_below_ms !== null)?.fast_below_ms;
  const rate = (rows, fb, steps) => meanSe(rows.map((b) => (b[steps] > 0 ? (b[fb] / b[steps]) * 100 : null)));
  const series = [];
  for (const condition of groupBy(adaptive, speedOf).keys()) {
    for (const [speed, fb, steps] of [['fast', 'explicit_feedback_fast', 'fast_steps'], ['slow', 'explicit_feedback_slow', 'slow_steps']]) {
      const stats = environments.map((env) => rate(adaptive.filter((b) => orBlank(b.environment) === env && speedOf(b) === condition), fb, steps));
      series.push({ label: `${condition}, ${speed}`, values: stats.map((s) => s.mean), errors: stats.map((s) => s.se), counts: stats.map((s) => s.n) });
    }
  }
  out.push(figure({
    title: 'Figure 6: explicit feedback when the adaptive agent moved fast and when slowly',
    yLabel: 'steps with feedback (%)', xLabel: 'environment',
    categories: environments, series, kind: 'dots',
    caption: `Adaptive-speed blocks: per block, the share of fast steps (interval < ${threshold} ms) and of slow steps that got explicit feedback; mean over blocks, error bars one standard error.`,
  }));
  return out;
}

function strategyTables(blocks, switches) {
  const withStrategy = blocks.filter((b) => b.strategy);
  const byCondition = groupBy(withStrategy, (b) => orBlank(b.condition));
  const rows = [...byCondition.entries()].map(([condition, rs]) => [condition,
    ...strategies.map((s) => {
      const n = rs.filter((b) => b.strategy === s).length;
      return `${n} (${formatNumber((100 * n) / rs.length, 0)}%)`;
    }),
    String(rs.length),
    formatNumber(meanSe(rs.map((b) => b.trainer_error)).mean, 3)]);
  const out = [dataTable('Tables I and III: strategy per training block (mu+ and mu- by the 0.5 rule)',
    ['condition', ...strategies, 'blocks', 'mean trainer error'], rows)];
  const switchRows = switches.map((s) => [s.condition, s.begin, s.end, String(s.blocks)]);
  out.push(dataTable('Table II: strategy in the first and the second half of each block',
    ['condition', 'first half', 'second half', 'blocks'], switchRows));
  return out;
}

function assignmentTable(counts) {
  const pct = (part, whole) => (whole > 0 ? ` (${formatNumber((100 * part) / whole, 1)}%)` : '');
  const header = ['', ...counts.map((c) => `${c.condition} · ${c.method}`)];
  const rows = [
    ['total steps', ...counts.map((c) => String(c.steps))],
    ['total feedbacks', ...counts.map((c) => `${c.feedback}${pct(c.feedback, c.steps)}`)],
    ['correct feedbacks', ...counts.map((c) => `${c.correct}${pct(c.correct, c.feedback)}`)],
    ['wrong feedbacks', ...counts.map((c) => `${c.wrong}${pct(c.wrong, c.feedback)}`)],
  ];
  return [dataTable('Table 2: steps, feedbacks, correct and wrong feedbacks per condition and method', header, rows)];
}

function likertFigures(items) {
  if (items.length === 0) return [el('p', { class: 'note' }, 'No Likert answer has been recorded yet.')];
  return items.map((item) => {
    const conditions = Object.keys(item.counts).sort();
    return figure({
      title: item.item, xLabel: 'answer', yLabel: 'answers (%)', categories: item.points, kind: 'bars',
      series: conditions.map((condition) => {
        const counts = item.counts[condition];
        const total = counts.reduce((a, b) => a + b, 0);
        return { label: condition, values: counts.map((n) => (total ? (100 * n) / total : null)), counts };
      }),
      caption: `“${item.wording}”: share of answers per condition (attention checks left out).`,
    });
  });
}

// Builds every section for `data`; returns {elements, plots} (plots to destroy on the next render).
export function paperSections(data) {
  const blocks = tableRows(data.blocks).filter((b) => b.phase_type === 'training');
  const plots = [];
  const elements = [];
  const kinds = data.kinds ?? [];
  if (kinds.includes('speed')) elements.push(section(plots, 'A Need for Speed (Peng et al.): Figures 4 to 6', ...speedFigures(blocks)));
  if (kinds.includes('strategy')) elements.push(section(plots, 'Learning Something from Nothing (Loftin et al.): Tables I to III', ...strategyTables(blocks, data.switches ?? [])));
  if (kinds.includes('assignment')) elements.push(section(plots, 'Action assignment (Raza et al.): Table 2', ...assignmentTable(data.assignment ?? [])));
  if (kinds.includes('likert')) elements.push(section(plots, 'Questionnaire answers (Likert items; Raza et al. Figures 7 to 11)', ...likertFigures(data.likert ?? [])));
  return { elements, plots };
}
