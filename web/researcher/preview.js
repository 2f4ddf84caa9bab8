// Preview a cell (POST /api/researcher/preview): the answer sets a preview
// participant's cookie in this browser, and the link opens the participant
// pages as them, in a new tab. Only the served study's cells can be
// previewed (its server runs their pages).
import { el } from './dom.js';
import { refreshParticipants } from './participants.js';
import { csrfToken } from './session.js';

const select = document.getElementById('preview-cell');
const status = document.getElementById('preview-status');

// Called with each snapshot's cells of the served study.
export function showPreviewCells(cells) {
  const labels = cells.map((c) => `${c.cell}: ${c.label}`);
  if ([...select.options].map((o) => o.textContent).join('\n') === labels.join('\n')) return;
  select.replaceChildren(...cells.map((c, i) => new Option(labels[i], String(c.cell))));
}

async function startPreview(event) {
  event.preventDefault();
  status.replaceChildren('Starting a preview…');
  try {
    const response = await fetch('../api/researcher/preview', {
      method: 'POST',
      credentials: 'same-origin',
      headers: { 'Content-Type': 'application/json', 'X-CSRF-Token': await csrfToken() },
      body: JSON.stringify({ cell: Number(select.value) }),
    });
    const answer = await response.json();
    if (!response.ok) {
      status.replaceChildren(`No preview: ${answer.error}`);
      return;
    }
    status.replaceChildren(`A preview participant of cell ${answer.cell} is ready: `,
      el('a', { href: answer.page, target: '_blank', rel: 'noopener' }, 'open the participant pages'),
      ' (in a new tab; a new preview replaces it in this browser).');
    refreshParticipants();
  } catch {
    status.replaceChildren('No preview: the server cannot be reached.');
  }
}

document.getElementById('preview-form').addEventListener('submit', startPreview);
