// The dashboard: polls the snapshot (/api/researcher/dashboard) every 2 s
// and the plot data (/api/researcher/plots) every 5 s, and fills the page
// with textContent only.
import { fillTable } from './dom.js';
import { fillDownloads } from './downloads.js';
import { paperSections } from './paper_plots.js';
import { refreshParticipants, startParticipants } from './participants.js';
import { showPreviewCells } from './preview.js';

const statusLine = document.getElementById('dashboard-status');
const select = document.getElementById('study-select');
let served = null;
let shownPlots = [];
let lastPlotData = '';

const stateOrder = ['started', 'consented', 'in_tutorial', 'training', 'completed', 'screened_out', 'excluded',
  'declined', 'abandoned'];
const stageNames = {
  started: 'Started', consented: 'Consented', passed_screening: 'Passed screening',
  began_training: 'Began training', completed: 'Completed',
};

const currentStudy = () => select.value || served;

async function getJson(url) {
  const response = await fetch(url, { credentials: 'same-origin' });
  if (response.status === 401) {
    window.location.assign('sign-in.html');
    throw new Error('signed out');
  }
  if (!response.ok) throw new Error(`status ${response.status}`);
  return response.json();
}

function ago(us, nowUs) {
  const s = Math.max(0, Math.round((nowUs - us) / 1e6));
  return s < 60 ? `${s} s ago` : `${Math.round(s / 60)} min ago`;
}

const ms = (v) => (v === null || v === undefined ? '–' : Number(v).toFixed(1));

function showSnapshot(data) {
  served = data.served;
  const names = data.studies.map((s) => s.study);
  if ([...select.options].map((o) => o.value).join('\n') !== names.join('\n')) {
    const keep = select.value || served;
    select.replaceChildren(...names.map((n) => new Option(n, n)));
    select.value = names.includes(keep) ? keep : served;
  }
  fillTable(document.getElementById('states'), data.studies, (s) => [s.study, ...stateOrder.map((k) => s.states[k])]);
  const study = data.studies.find((s) => s.study === currentStudy()) ?? { cells: [], funnel: [] };
  fillTable(document.getElementById('cells'), study.cells, (c) => [c.cell, c.label, c.fill, c.assigned]);
  showPreviewCells(data.studies.find((s) => s.study === served)?.cells ?? []);
  const started = study.funnel[0]?.count ?? 0;
  fillTable(document.getElementById('funnel'), study.funnel, (f) => [stageNames[f.stage] ?? f.stage, f.count,
    started ? `${Math.round((100 * f.count) / started)}%` : '–']);
  fillTable(document.getElementById('live'), data.live, (p) => [
    p.preview ? `${p.participant} (preview)` : p.participant, p.condition || '–',
    p.phase.type ? `${p.phase.index}: ${p.phase.type} (${p.phase.id})` : `${p.phase.index}`,
    p.block ? `${p.block.type}: ${p.block.environment}` : '–',
    p.block ? p.block.steps : '–',
    ago(p.last_seen_us, data.generated_us),
    ms(p.block?.rtt_ms), ms(p.block?.clock_offset_spread_ms),
    p.block && p.block.lateness_mean_ms !== null ? `${ms(p.block.lateness_mean_ms)} / ${ms(p.block.lateness_max_ms)}` : '–',
  ]);
  statusLine.textContent = `Updated ${new Date().toLocaleTimeString()}: ${data.live.length} live participant(s).`;
}

async function refresh() {
  try {
    showSnapshot(await getJson('../api/researcher/dashboard'));
  } catch (error) {
    if (error.message !== 'signed out') statusLine.textContent = 'The server cannot be reached; retrying.';
  }
}

async function refreshPlots() {
  const plotStatus = document.getElementById('plots-status');
  try {
    const data = await getJson(`../api/researcher/plots?study=${encodeURIComponent(currentStudy() ?? '')}`);
    const text = JSON.stringify({ ...data, computed_us: 0, compute_us: 0 });
    if (text === lastPlotData) return; // nothing new: keep the drawn plots
    lastPlotData = text;
    for (const p of shownPlots) p.destroy();
    const { elements, plots } = paperSections(data);
    shownPlots = plots;
    document.getElementById('plots').replaceChildren(...elements);
    const blocks = data.blocks ? data.blocks.rows.length : 0;
    plotStatus.textContent = elements.length === 0
      ? 'This study has no blocks or questions the papers\u2019 plots apply to.'
      : `From ${blocks} block row(s) of blocks.csv, computed ${new Date(data.computed_us / 1000).toLocaleTimeString()}`
        + ` in ${(data.compute_us / 1e6).toFixed(1)} s (recomputed at most every ${Math.max(4, (10 * data.compute_us) / 1e6).toFixed(0)} s).`;
  } catch (error) {
    if (error.message !== 'signed out') plotStatus.textContent = 'The plot data cannot be read; retrying.';
  }
}

document.getElementById('sign-out').addEventListener('click', async () => {
  const session = await fetch('../api/researcher/session', { credentials: 'same-origin' }).then((r) => r.json());
  await fetch('../api/researcher/sign-out', {
    method: 'POST',
    headers: { 'X-CSRF-Token': session.csrf_token },
    credentials: 'same-origin',
  });
  window.location.assign('sign-in.html');
});

select.addEventListener('change', () => { lastPlotData = ''; refresh(); refreshPlots(); refreshParticipants(); });

getJson('../api/researcher/exports')
  .then((data) => fillDownloads(document.getElementById('downloads'), data.files, currentStudy))
  .catch(() => { document.getElementById('download-status').textContent = 'The list of export files cannot be read.'; });

await refresh();
refreshPlots();
startParticipants(currentStudy);
setInterval(refresh, 2000);
setInterval(refreshPlots, 5000);
