// The researcher session's CSRF token, asked for right before each
// state-changing request (it changes when the session is renewed).
export async function csrfToken() {
  const session = await fetch('../api/researcher/session', { credentials: 'same-origin' });
  if (!session.ok) throw new Error('signed out');
  return (await session.json()).csrf_token;
}
