// The participant list (GET /api/researcher/participants): state, panel id,
// duration, attention checks and screenings per participant, a Withdraw
// button on each (a dialog asks for the reason and confirmation, then
// POST /api/researcher/withdraw), and Prolific's bulk lists to copy.
import { el } from './dom.js';
import { csrfToken } from './session.js';

const table = document.getElementById('participants');
const statusFilter = document.getElementById('participant-status');
const listStatus = document.getElementById('participants-status');
const withdrawStatus = document.getElementById('withdraw-status');
const dialog = document.getElementById('withdraw-dialog');
const reasonInput = document.getElementById('withdraw-reason');
const whoLine = document.getElementById('withdraw-who');
let studyOf = () => '';
let chosen = null;

function duration(seconds) {
  const s = Math.round(seconds);
  return s < 60 ? `${s} s` : s < 3600 ? `${Math.floor(s / 60)} min ${s % 60} s` : `${(s / 3600).toFixed(1)} h`;
}

const attention = (a) => (a.asked === 0 ? '–' : `${a.passed} of ${a.asked} passed`);
const screening = (p) => {
  const parts = p.screenings.map((s) => `${s.kind}: ${s.passed ? 'passed' : 'failed'}`);
  if (p.requirements_unmet.length > 0) parts.push(`device: ${p.requirements_unmet.join(', ')} not met`);
  return parts.length ? parts.join('; ') : '–';
};

function row(p) {
  const button = el('button', { type: 'button', class: 'link', 'aria-label': `Withdraw participant ${p.participant_id}` },
    'Withdraw');
  button.addEventListener('click', () => {
    chosen = p;
    whoLine.textContent = `Participant ${p.participant_id}`
      + (p.external_id ? ` (${p.source} ID ${p.external_id})` : '') + `, ${p.status}.`;
    reasonInput.value = '';
    dialog.showModal();
  });
  const id = p.preview ? [el('code', {}, p.participant_id), ' (preview)'] : [el('code', {}, p.participant_id)];
  const cells = [el('span', {}, ...id), p.external_id ?? '–', p.status, p.condition ?? '–',
    duration(p.duration_s), attention(p.attention), screening(p), button];
  return el('tr', {}, ...cells.map((c) => el('td', {}, c)));
}

function fillList(id, ids) {
  document.getElementById(id).value = ids.join('\n');
  document.getElementById(`${id}-count`).textContent = String(ids.length);
}

export async function refreshParticipants() {
  const query = new URLSearchParams({ study: studyOf(), status: statusFilter.value });
  const response = await fetch(`../api/researcher/participants?${query}`, { credentials: 'same-origin' });
  if (!response.ok) {
    listStatus.textContent = 'The participant list cannot be read; retrying.';
    return;
  }
  const data = await response.json();
  table.tBodies[0].replaceChildren(...data.participants.map(row));
  listStatus.textContent = data.shown < data.total
    ? `The newest ${data.shown} of ${data.total} participant(s).` : `${data.total} participant(s).`;
  fillList('list-approve', data.lists.approve);
  fillList('list-screened-out', data.lists.screened_out);
  fillList('list-return', data.lists.return);
}

async function withdrawChosen() {
  const p = chosen;
  withdrawStatus.textContent = `Withdrawing ${p.participant_id}…`;
  try {
    const response = await fetch('../api/researcher/withdraw', {
      method: 'POST',
      credentials: 'same-origin',
      headers: { 'Content-Type': 'application/json', 'X-CSRF-Token': await csrfToken() },
      body: JSON.stringify({ participant_id: p.participant_id, study: studyOf(),
        reason: reasonInput.value.trim() || undefined }),
    });
    const answer = await response.json();
    withdrawStatus.textContent = response.ok
      ? `Participant ${answer.withdrawn} withdrawn: ${answer.rows_deleted} rows deleted.`
      : `Not withdrawn: ${answer.error}`;
  } catch {
    withdrawStatus.textContent = 'Not withdrawn: the server cannot be reached.';
  }
  await refreshParticipants();
}

export function startParticipants(currentStudy) {
  studyOf = currentStudy;
  statusFilter.addEventListener('change', refreshParticipants);
  document.getElementById('withdraw-confirm').addEventListener('click', (event) => {
    event.preventDefault();
    dialog.close();
    withdrawChosen();
  });
  document.getElementById('withdraw-cancel').addEventListener('click', () => dialog.close());
  refreshParticipants();
  setInterval(refreshParticipants, 10000);
}
