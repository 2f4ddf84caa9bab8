// The participant API (docs/PARTICIPANT_API.md) as promises of
// {status, body}. A network failure answers status 0, so the pages can say
// "could not save" in the study's words and offer a retry.

async function call(method, path, body) {
  try {
    const response = await fetch(path, {
      method,
      credentials: 'same-origin',
      cache: 'no-store',
      headers: body === undefined ? {} : { 'Content-Type': 'application/json' },
      body: body === undefined ? undefined : JSON.stringify(body),
    });
    let json = null;
    try { json = await response.json(); } catch { json = null; }
    return { status: response.status, body: json ?? {} };
  } catch {
    return { status: 0, body: {} };
  }
}

const wait = (ms) => new Promise((resolve) => { setTimeout(resolve, ms); });

export function startParticipant(query) {
  return call('POST', 'api/participants', { query });
}

export function currentFlow() {
  return call('GET', 'api/flow');
}

// 409 {"retry": true} means an earlier copy of this submission is still
// being saved: ask again shortly (bounded), the answer is then "duplicate".
export async function submitPhase(index, body) {
  for (let tries = 0; ; tries += 1) {
    const answer = await call('POST', `api/phases/${index}`, body);
    if (answer.status !== 409 || !answer.body.retry || tries >= 20) return answer;
    await wait(250);
  }
}
