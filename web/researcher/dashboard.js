// The dashboard: polls /api/researcher/dashboard every 2 s and fills the
// tables with textContent only.
const status = document.getElementById('dashboard-status');

function fill(tableId, rows, cells) {
  const body = document.querySelector(`#${tableId} tbody`);
  body.replaceChildren(...rows.map((row) => {
    const tr = document.createElement('tr');
    for (const value of cells(row)) {
      const td = document.createElement('td');
      td.textContent = String(value);
      tr.append(td);
    }
    return tr;
  }));
}

async function refresh() {
  try {
    const response = await fetch('/api/researcher/dashboard', { credentials: 'same-origin' });
    if (response.status === 401) {
      window.location.assign('/researcher/sign-in.html');
      return;
    }
    const data = await response.json();
    fill('studies', data.studies, (s) => [s.study, s.sessions, s.steps, s.feedback]);
    fill('live', data.live, (s) => [s.session_id.slice(0, 8), s.study, s.environment, s.steps, s.feedback,
      new Date(s.last_seen_us / 1000).toLocaleTimeString()]);
    status.textContent = `Updated ${new Date().toLocaleTimeString()}; ${data.live.length} live session(s).`;
  } catch {
    status.textContent = 'The server cannot be reached; retrying.';
  }
}

document.getElementById('sign-out').addEventListener('click', async () => {
  const session = await fetch('/api/researcher/session', { credentials: 'same-origin' }).then((r) => r.json());
  await fetch('/api/researcher/sign-out', {
    method: 'POST',
    headers: { 'X-CSRF-Token': session.csrf_token },
    credentials: 'same-origin',
  });
  window.location.assign('/researcher/sign-in.html');
});

refresh();
setInterval(refresh, 2000);
