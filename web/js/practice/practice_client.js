// The practice routes (docs/PARTICIPANT_API.md, "Practice phases") with
// resend until the server answers: every input carries the next `seq`; a
// resend of the same seq is answered with the stored outcome, never stored
// twice. Answers that ask to retry (409 busy, 429, 503, network errors) are
// retried with a growing pause; other errors are reported to the caller.

const RETRY_STATUSES = new Set([409, 429, 502, 503, 504]);

export class PracticeError extends Error {
  constructor(status, body) {
    super(body?.error ?? `HTTP ${status}`);
    this.status = status;
    this.body = body;
  }
}

function pause(ms) {
  return new Promise((resolve) => { setTimeout(resolve, ms); });
}

export class PracticeClient {
  // `onRetrying(true|false)` tells the page when it is waiting on the network.
  constructor({ onRetrying = () => {} } = {}) {
    this.onRetrying = onRetrying;
  }

  async #request(method, path, body) {
    let delay = 250;
    for (let attempt = 0; ; attempt += 1) {
      let response = null;
      let data = null;
      try {
        response = await fetch(path, {
          method,
          credentials: 'same-origin',
          headers: body ? { 'Content-Type': 'application/json' } : {},
          body: body ? JSON.stringify(body) : undefined,
        });
        data = await response.json().catch(() => null);
      } catch {
        response = null; // offline or the server restarting: try again
      }
      if (response && response.ok) {
        if (attempt > 0) this.onRetrying(false);
        return data;
      }
      const retry = !response || (RETRY_STATUSES.has(response.status) && (data?.retry || response.status !== 409));
      if (!retry) {
        if (attempt > 0) this.onRetrying(false);
        throw new PracticeError(response.status, data);
      }
      if (attempt === 1) this.onRetrying(true);
      await pause(delay);
      delay = Math.min(delay * 2, 4000);
    }
  }

  view() {
    return this.#request('GET', 'api/practice');
  }

  move(body) {
    return this.#request('POST', 'api/practice/move', body);
  }

  answer(body) {
    return this.#request('POST', 'api/practice/answer', body);
  }
}
