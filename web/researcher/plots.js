// uPlot figures for categorical data: grouped dot plots (means with error
// bars of one standard error) and grouped bars. Each (category, series)
// pair gets its own x slot, so groups never overlap. The categories are
// named under the plot in page text (wrapped within their group's width, so
// long commands never run into each other), then the x label; the legend
// shows each series' colour. Each figure carries its numbers as a table too,
// so no reading depends on colour or on seeing the canvas.
import uPlot from '../vendor/uPlot.esm.js';
import { el, dataTable, formatNumber } from './dom.js';

// Colour-blind-safe and at least 4.5:1 on white.
export const palette = ['#1f4e9e', '#a34f00', '#2e7031', '#6a1b9a'];

function slots(categories, seriesCount) {
  const width = seriesCount + 1; // one empty slot between groups
  const xs = [];
  for (let c = 0; c < categories.length; c += 1) {
    for (let s = 0; s < seriesCount; s += 1) xs.push(c * width + s);
  }
  const centre = (c) => c * width + (seriesCount - 1) / 2;
  return { xs, width, centre };
}

// One label per category under its group: the groups are evenly spaced,
// so the labels tile a row, each as wide as its group (positions from the
// plot's own scale, which does not need the figure to be on the page yet).
function categoryLabels(u, spec, layout, holder) {
  holder.replaceChildren();
  const slot = u.valToPos(layout.width, 'x') - u.valToPos(0, 'x');
  const first = u.bbox.left / devicePixelRatio + u.valToPos(layout.centre(0), 'x') - slot / 2;
  holder.style.paddingLeft = `${Math.max(0, first)}px`;
  for (const name of spec.categories) {
    const span = el('span', { class: 'plot-category' }, name);
    span.style.flex = `0 0 ${slot}px`;
    holder.append(span);
  }
}

function errorBars(seriesList, layout) {
  return (u) => {
    const { ctx } = u;
    ctx.save();
    ctx.lineWidth = 1.5 * devicePixelRatio;
    seriesList.forEach((series, s) => {
      if (!series.errors) return;
      ctx.strokeStyle = palette[s % palette.length];
      series.values.forEach((v, c) => {
        const e = series.errors[c];
        if (v === null || e === null || e === undefined) return;
        const x = u.valToPos(c * layout.width + s, 'x', true);
        const top = u.valToPos(v + e, 'y', true);
        const bottom = u.valToPos(v - e, 'y', true);
        const cap = 4 * devicePixelRatio;
        ctx.beginPath();
        ctx.moveTo(x, top); ctx.lineTo(x, bottom);
        ctx.moveTo(x - cap, top); ctx.lineTo(x + cap, top);
        ctx.moveTo(x - cap, bottom); ctx.lineTo(x + cap, bottom);
        ctx.stroke();
      });
    });
    ctx.restore();
  };
}

// spec: {title, xLabel, yLabel, categories: [text], series: [{label, values: [number|null],
//        errors?: [number|null], counts?: [n]}], kind: 'dots'|'bars', yMin?, yMax?}
export function figure(spec, width = 520) {
  const layout = slots(spec.categories, spec.series.length);
  const data = [layout.xs];
  spec.series.forEach((series, s) => {
    const column = layout.xs.map(() => null);
    series.values.forEach((v, c) => { column[c * spec.series.length + s] = v; });
    data.push(column);
  });
  const top = Math.max(0, ...spec.series.flatMap((se) => se.values.map((v, c) => (v ?? 0) + (se.errors?.[c] ?? 0))));
  const bottom = Math.min(0, ...spec.series.flatMap((se) => se.values.map((v) => v ?? 0)));
  const bars = spec.kind === 'bars' ? uPlot.paths.bars({ size: [0.9, 60], align: 0 }) : null;
  const options = {
    title: spec.title,
    width,
    height: 260,
    scales: {
      x: { time: false, range: [-0.75, layout.xs[layout.xs.length - 1] + 0.75] },
      // A little room below and above, so a point at the edge stays whole.
      y: { range: [spec.yMin ?? bottom - 0.05 * ((top - bottom) || 1), spec.yMax ?? (top > 0 ? top * 1.1 : 1)] },
    },
    axes: [
      // The category names are page text under the plot (categoryLabels), not canvas ticks.
      { splits: () => spec.categories.map((_, c) => layout.centre(c)), values: (u, splits) => splits.map(() => ''),
        grid: { show: false }, size: 12 },
      { label: spec.yLabel, size: 60 },
    ],
    series: [
      { label: spec.xLabel, value: (u, x) => (x === null ? '' : spec.categories[Math.floor(x / layout.width)] ?? '') },
      ...spec.series.map((series, s) => ({
        label: series.label,
        stroke: palette[s % palette.length],
        // Dots draw no path, but the legend marker takes the fill: without it the marker stays blank.
        fill: palette[s % palette.length],
        width: bars ? 1 : 0,
        paths: bars ?? (() => null),
        points: { show: !bars, size: 9, fill: palette[s % palette.length] },
        spanGaps: false,
      })),
    ],
    legend: { show: spec.series.length > 1 || Boolean(spec.series[0]?.label) },
    hooks: { draw: [errorBars(spec.series, layout)], ready: [(u) => categoryLabels(u, spec, layout, labels)] },
  };
  const holder = el('div', { class: 'plot', role: 'img', 'aria-label': `${spec.title}: plot; the numbers are in the table below it` });
  const labels = el('div', { class: 'plot-categories', 'aria-hidden': 'true' });
  const fig = el('figure', {}, holder, labels, el('p', { class: 'plot-x-label' }, spec.xLabel));
  const plot = new uPlot(options, data, holder);
  const header = [spec.xLabel, ...spec.series.map((s) => s.label || spec.yLabel)];
  const rows = spec.categories.map((category, c) => [category, ...spec.series.map((s) => {
    const v = s.values[c];
    const parts = [formatNumber(v, 2)];
    if (s.errors && s.errors[c] !== null && s.errors[c] !== undefined) parts.push(`± ${formatNumber(s.errors[c], 2)}`);
    if (s.counts) parts.push(`(n = ${s.counts[c]})`);
    return parts.join(' ');
  })]);
  const details = el('details', {}, el('summary', {}, `${spec.title}: the numbers`),
    dataTable(`${spec.title} (${spec.yLabel})`, header, rows));
  fig.append(el('figcaption', {}, spec.caption ?? spec.title), details);
  return { element: fig, plot };
}
