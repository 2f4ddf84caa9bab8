// The sign-in form: posts JSON, then opens the page the researcher asked for
// (this page is also what a guarded page answers with before sign-in).
const form = document.getElementById('sign-in-form');
const status = document.getElementById('sign-in-status');

form.addEventListener('submit', async (event) => {
  event.preventDefault();
  status.textContent = 'Signing in…';
  const body = JSON.stringify({
    name: form.elements.name.value,
    password: form.elements.password.value,
  });
  let response;
  try {
    response = await fetch('../api/researcher/sign-in', {
      method: 'POST',
      headers: { 'Content-Type': 'application/json' },
      body,
      credentials: 'same-origin',
    });
  } catch {
    status.textContent = 'The server cannot be reached. Check the connection and try again.';
    return;
  }
  if (response.ok) {
    status.textContent = 'Signed in.';
    const here = window.location.pathname;
    window.location.assign(here.endsWith('sign-in.html') ? './' : here);
    return;
  }
  const answer = await response.json().catch(() => ({}));
  status.textContent = answer.error ? `Not signed in: ${answer.error}.` : `Not signed in (error ${response.status}).`;
});
