// Shared helpers of the fewgrasp serve pages: API calls, the status line, page switching.
'use strict';
const fg = {
  config: null,
  async api(path, options) {
    const res = await fetch(path, options);
    const text = await res.text();
    let body;
    try { body = JSON.parse(text); } catch (e) { body = { error: text || res.statusText }; }
    if (!res.ok) { const err = new Error(body.error || res.statusText); err.body = body; throw err; }
    return body;
  },
  get(path, params) { return fg.api(path + '?' + new URLSearchParams(params)); },
  post(path, json) {
    return fg.api(path, { method: 'POST', headers: { 'Content-Type': 'application/json' }, body: JSON.stringify(json) });
  },
  status(text) { document.getElementById('status').textContent = text; },
  message(el, text, kind) { el.textContent = text; el.className = 'message ' + (kind || ''); },
  fillRoots(select) {
    select.innerHTML = '';
    for (const r of fg.config.roots) {
      const o = document.createElement('option');
      o.value = r.index; o.textContent = (r.writable ? 'out: ' : '') + r.path;
      select.appendChild(o);
    }
  },
  showPage() {
    const page = (location.hash || '#demonstrate').slice(1);
    for (const p of ['demonstrate', 'inspect']) {
      document.getElementById('page-' + p).hidden = p !== page;
      document.getElementById('tab-' + p).classList.toggle('active', p === page);
    }
    document.dispatchEvent(new CustomEvent('fg-page', { detail: page }));
  },
};
window.addEventListener('hashchange', fg.showPage);
window.addEventListener('load', async () => {
  try {
    fg.config = await fg.get('/api/config', {});
    document.dispatchEvent(new Event('fg-config'));
    fg.showPage();
    fg.status('ready');
  } catch (e) { fg.status('cannot reach the server: ' + e.message); }
});
