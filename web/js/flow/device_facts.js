// What the consent page measures of the participant's device and browser
// while they read: the window's size, the pixel ratio, the pointer, touch
// points, the Page Visibility API, and the display's frame interval (the
// median requestAnimationFrame interval over about a second). The server
// stores it (participant_devices) and applies the study's requirements; the
// same rules here only spare a participant whose device falls short from
// reading a consent they cannot give (server/phases/device_facts.cpp).

const MEASURE_MS = 1000;
const MIN_FRAMES = 30;
// A page that draws no frames (hidden, throttled) is answered without a rate.
const GIVE_UP_MS = 5000;

function media(query) {
  return typeof window.matchMedia === 'function' && window.matchMedia(query).matches;
}

function median(values) {
  if (values.length === 0) return null;
  const sorted = [...values].sort((a, b) => a - b);
  const mid = Math.floor(sorted.length / 2);
  return sorted.length % 2 ? sorted[mid] : (sorted[mid - 1] + sorted[mid]) / 2;
}

function facts(frameTimes) {
  const intervals = frameTimes.slice(1).map((t, i) => t - frameTimes[i]).filter((d) => d > 0 && d <= 1000);
  const interval = median(intervals);
  return {
    user_agent: String(navigator.userAgent ?? '').slice(0, 512),
    viewport_width: Math.max(0, Math.round(window.innerWidth)),
    viewport_height: Math.max(0, Math.round(window.innerHeight)),
    device_pixel_ratio: Math.min(16, window.devicePixelRatio > 0 ? window.devicePixelRatio : 1),
    frame_interval_ms: interval === null ? null : Math.round(interval * 1000) / 1000,
    frames_measured: intervals.length,
    primary_pointer: media('(pointer: fine)') ? 'fine' : media('(pointer: coarse)') ? 'coarse' : 'none',
    any_fine_pointer: media('(any-pointer: fine)'),
    max_touch_points: Math.min(256, Math.max(0, Number(navigator.maxTouchPoints) || 0)),
    visibility_api: typeof document.visibilityState === 'string',
  };
}

// Resolves with the facts once about a second of frames was seen.
export function measureDevice() {
  return new Promise((resolve) => {
    const times = [];
    let done = false;
    const finish = () => {
      if (done) return;
      done = true;
      resolve(facts(times));
    };
    const tick = (t) => {
      if (done) return;
      times.push(t);
      if (times.length > MIN_FRAMES && t - times[0] >= MEASURE_MS) finish();
      else requestAnimationFrame(tick);
    };
    requestAnimationFrame(tick);
    setTimeout(finish, GIVE_UP_MS);
  });
}

export function mobileBrowser(userAgent, maxTouchPoints) {
  if (/Mobi|Android|iPhone|iPad|iPod/.test(userAgent)) return true;
  // iPadOS Safari asks for desktop pages as a Mac; Macs have no touch screen.
  return userAgent.includes('Macintosh') && maxTouchPoints > 1;
}

// The study's requirements (the consent view's params.requirements) that
// `device` falls short of, by name; empty when all are met.
export function unmetRequirements(device, req) {
  const unmet = [];
  const view = req.min_viewport ?? {};
  if (device.viewport_width < (view.width ?? 0) || device.viewport_height < (view.height ?? 0)) unmet.push('min_viewport');
  if (req.min_refresh_hz > 0 && (device.frame_interval_ms === null || 1000 / device.frame_interval_ms < req.min_refresh_hz)) {
    unmet.push('min_refresh_hz');
  }
  if (req.no_touch_only && !device.any_fine_pointer) unmet.push('no_touch_only');
  if (req.desktop_browser && mobileBrowser(device.user_agent, device.max_touch_points)) unmet.push('desktop_browser');
  return unmet;
}
