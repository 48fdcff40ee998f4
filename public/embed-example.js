// The example host page's script: keeps two Quaternion Lab frames in sync through the postMessage
// protocol (README, "Embedding"). Text only (textContent); the frames' messages are data, never HTML.
// The frames kept in sync (a frame with data-auto-height only reports its height).
const frames = [...document.querySelectorAll('iframe[data-qlab]:not([data-auto-height])')];
const allFrames = [...document.querySelectorAll('iframe[data-qlab]')];
const log = document.getElementById('log');
const origin = location.origin;

function say(text) {
  log.textContent = `${text}\n${log.textContent}`.slice(0, 4000);
}

function frameOf(source) {
  return allFrames.find((f) => f.contentWindow === source);
}

/** The parameters both frames share: everything but the language and the theme of each reader. */
function shared(params) {
  const out = {};
  for (const [k, v] of Object.entries(params)) if (k !== 'lang' && k !== 'theme') out[k] = v;
  return out;
}

// Requests carry an `id`, and a frame's answer carries it back. Forwarded to the other frame: a
// frame's change notifications (no id) and the answers to this page's own "set" buttons ('set-…').
// Not forwarded: the answers to the copies sent to keep the frames in sync ('sync-…'), which are
// echoes and would bounce an older state back and forth, and answers to anyone's get-state.
let nextId = 1;
function send(frame, message, kind) {
  frame.contentWindow?.postMessage({ ...message, id: `${kind}-${nextId++}` }, origin);
}

window.addEventListener('message', (e) => {
  const from = frameOf(e.source);
  const d = e.data;
  if (!from || !d || typeof d !== 'object' || typeof d.type !== 'string') return;
  if (d.type === 'qlab:ready') say(`${from.id}: ready (${String(d.scene)})`);
  else if (d.type === 'qlab:resize') {
    const height = Number(d.height);
    say(`${from.id}: content height ${height} px`);
    // A frame with embedHeight=auto gets the height its content asks for (within sane bounds).
    if (from.hasAttribute('data-auto-height') && Number.isFinite(height))
      from.style.height = `${Math.min(4000, Math.max(240, Math.ceil(height)))}px`;
  } else if (!frames.includes(from)) return;
  else if (d.type === 'qlab:state') {
    const params = shared(d.params ?? {});
    say(`${from.id}: state ${JSON.stringify([d.scene, params]).slice(0, 160)}`);
    if (d.id !== undefined && !(typeof d.id === 'string' && d.id.startsWith('set-'))) return;
    for (const other of frames) {
      if (other !== from)
        send(other, { type: 'qlab:set-state', params: { scene: d.scene, ...params } }, 'sync');
    }
  }
});

document.getElementById('set-i').addEventListener('click', () => {
  send(frames[0], { type: 'qlab:set-state', params: { q: [0, 1, 0, 0] } }, 'set');
});
let step = 3;
document.getElementById('set-step').addEventListener('click', () => {
  step = (step % 8) + 1;
  send(frames[1], { type: 'qlab:set-state', params: { step } }, 'set');
});
document.getElementById('get').addEventListener('click', () => {
  for (const f of frames) send(f, { type: 'qlab:get-state' }, 'get');
});
