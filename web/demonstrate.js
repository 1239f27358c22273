// The Demonstrate page: open a recording, mark o1 / o2 grasps (and p2) on frames, save a support set.
'use strict';
(() => {
  const $ = (id) => document.getElementById(id);
  const JAW_LENGTH_M = 0.020, JAW_THICKNESS_M = 0.008;  // drawn finger pads, to scale
  const D = {
    root: 0, path: '', listing: null, stem: null, image: null, zoom: 1,
    target: 'o1', markP2: false, labels: {}, order: [], probes: {}, history: [], drag: null,
  };
  const colours = { o1: '#e02828', o2: '#285af0' };

  const snapshot = () => JSON.stringify({ labels: D.labels, order: D.order });
  function remember() { D.history.push(snapshot()); if (D.history.length > 200) D.history.shift(); }
  function undo() {
    if (!D.history.length) return;
    const s = JSON.parse(D.history.pop());
    D.labels = s.labels; D.order = s.order;
    redraw(); listShots();
  }

  async function openFolder(root, path) {
    try {
      const l = await fg.get('/api/list', { root, path });
      D.root = root; D.path = path; D.listing = l;
      $('d-root').value = root;
      $('d-path').textContent = '/' + path;
      const entries = $('d-entries'); entries.innerHTML = '';
      if (path) addEntry(entries, '..', true, () => openFolder(root, path.split('/').slice(0, -1).join('/')));
      for (const e of l.entries) if (e.dir) addEntry(entries, e.name, true, () => openFolder(root, path ? path + '/' + e.name : e.name));
      const frames = $('d-frames'); frames.innerHTML = '';
      if (l.recording) {
        for (const f of l.recording.frames) addEntry(frames, f.stem, false, () => openFrame(f.stem)).dataset.stem = f.stem;
        if (l.recording.frames.length) openFrame(l.recording.frames[0].stem);
      } else {
        frames.innerHTML = '<li class="hint">' + (l.not_recording || 'not a recording') + '</li>';
      }
      D.labels = {}; D.order = []; D.history = []; listShots();
    } catch (e) { fg.message($('d-message'), e.message, 'error'); }
  }
  function addEntry(list, name, dir, onClick) {
    const li = document.createElement('li');
    li.textContent = name; if (dir) li.className = 'dir';
    li.addEventListener('click', onClick);
    list.appendChild(li);
    return li;
  }

  function openFrame(stem) {
    const f = D.listing.recording.frames.find((x) => x.stem === stem);
    const img = new Image();
    img.onload = () => { D.image = img; D.stem = stem; fitZoom(); redraw(); fg.status('frame ' + stem + ' ' + img.width + '×' + img.height); };
    img.onerror = () => fg.message($('d-message'), 'cannot load ' + f.rgb, 'error');
    img.src = '/api/file?' + new URLSearchParams({ root: D.root, path: f.rgb });
    for (const li of $('d-frames').children) li.classList.toggle('current', li.dataset.stem === stem);
  }
  function stepFrame(delta) {
    if (!D.listing || !D.listing.recording) return;
    const frames = D.listing.recording.frames;
    const i = frames.findIndex((f) => f.stem === D.stem);
    const j = Math.min(frames.length - 1, Math.max(0, i + delta));
    if (j !== i) openFrame(frames[j].stem);
  }

  function fitZoom() {
    const v = $('d-viewer');
    const z = Math.min(v.clientWidth / D.image.width, v.clientHeight / D.image.height);
    setZoom(Math.max(1, Math.floor(z * 4) / 4));
  }
  function setZoom(z) {
    D.zoom = Math.min(8, Math.max(0.25, z));
    $('d-zoom').textContent = Math.round(D.zoom * 100) + '%';
    redraw();
  }

  function probe(stem, target) { return (D.probes[stem] || {})[target]; }
  function pxPerM(stem, target) { const p = probe(stem, target); return p && p.px_per_m > 0 ? p.px_per_m : 0; }

  function drawGripper(ctx, g, colour, ppm) {
    const a = g.angle * Math.PI / 180, ux = Math.cos(a), uy = -Math.sin(a);  // closing direction, image axes
    const half = g.width / 2, jaw = ppm ? JAW_LENGTH_M * ppm : 12, thick = ppm ? JAW_THICKNESS_M * ppm : 4;
    ctx.strokeStyle = colour; ctx.fillStyle = colour; ctx.lineWidth = 1.5 / D.zoom;
    ctx.beginPath(); ctx.moveTo(g.x - ux * half, g.y - uy * half); ctx.lineTo(g.x + ux * half, g.y + uy * half); ctx.stroke();
    for (const s of [-1, 1]) {  // a finger pad beyond each end of the opening, across the closing line
      const cx = g.x + s * ux * (half + thick / 2), cy = g.y + s * uy * (half + thick / 2);
      ctx.save(); ctx.translate(cx, cy); ctx.rotate(Math.atan2(uy, ux));
      ctx.globalAlpha = 0.55; ctx.fillRect(-thick / 2, -jaw / 2, thick, jaw); ctx.restore();
    }
    ctx.beginPath(); ctx.arc(g.x, g.y, 3 / D.zoom, 0, 2 * Math.PI); ctx.fill();
    if (g.p2) {
      ctx.setLineDash([4 / D.zoom, 3 / D.zoom]);
      ctx.beginPath(); ctx.moveTo(g.x, g.y); ctx.lineTo(g.p2[0], g.p2[1]); ctx.stroke(); ctx.setLineDash([]);
      ctx.beginPath(); ctx.arc(g.p2[0], g.p2[1], 5 / D.zoom, 0, 2 * Math.PI); ctx.stroke();
    }
  }

  function redraw() {
    const c = $('d-canvas');
    if (!D.image) return;
    c.width = Math.round(D.image.width * D.zoom); c.height = Math.round(D.image.height * D.zoom);
    const ctx = c.getContext('2d');
    ctx.imageSmoothingEnabled = false;
    ctx.setTransform(D.zoom, 0, 0, D.zoom, 0, 0);
    ctx.drawImage(D.image, 0, 0);
    const l = D.labels[D.stem] || {};
    for (const t of ['o1', 'o2']) if (l[t]) drawGripper(ctx, l[t], colours[t], pxPerM(D.stem, t));
    if (D.drag) {
      const p = probe(D.stem, D.target), g = l[D.target];
      if (p && g) {
        ctx.setLineDash([5 / D.zoom, 4 / D.zoom]); ctx.strokeStyle = '#ffca28';
        ctx.beginPath(); ctx.arc(g.x, g.y, p.max_width_px / 2, 0, 2 * Math.PI); ctx.stroke(); ctx.setLineDash([]);
      }
    }
    const g = l[D.target];
    const ppm = pxPerM(D.stem, D.target);
    $('d-readout').textContent = g
      ? `${D.target}: x ${g.x.toFixed(1)}  y ${g.y.toFixed(1)}  angle ${g.angle.toFixed(1)}°  opening ${g.width.toFixed(1)} px` +
        (ppm ? ` = ${(g.width / ppm * 1000).toFixed(1)} mm` : '') + (g.p2 ? `  p2 (${g.p2[0].toFixed(1)}, ${g.p2[1].toFixed(1)})` : '')
      : `${D.target}: not marked on ${D.stem || '(no frame)'}`;
    for (const b of document.querySelectorAll('button.mode'))
      b.classList.toggle('active', D.markP2 ? b.dataset.mode === 'p2' : b.dataset.mode === D.target);
  }

  function listShots() {
    const ol = $('d-shots'); ol.innerHTML = '';
    D.order = D.order.filter((s) => D.labels[s] && D.labels[s].o1 && D.labels[s].o2);
    for (const s of Object.keys(D.labels)) if (D.labels[s].o1 && D.labels[s].o2 && !D.order.includes(s)) D.order.push(s);
    for (const s of D.order) { const li = document.createElement('li'); li.textContent = s; ol.appendChild(li); }
    const partial = Object.keys(D.labels).filter((s) => !D.order.includes(s) && (D.labels[s].o1 || D.labels[s].o2));
    if (partial.length) { const li = document.createElement('li'); li.className = 'hint'; li.textContent = 'incomplete: ' + partial.join(', '); ol.appendChild(li); }
  }

  function imagePoint(ev) {
    const r = $('d-canvas').getBoundingClientRect();
    return { x: (ev.clientX - r.left) / D.zoom, y: (ev.clientY - r.top) / D.zoom };
  }
  const clampWidth = (w, p) => Math.max(1, Math.min(w, p ? p.max_width_px : 200, 200));

  async function onPress(ev) {
    if (!D.image || ev.button !== 0) return;
    ev.preventDefault();
    const p = imagePoint(ev);
    const l = D.labels[D.stem] = D.labels[D.stem] || {};
    remember();
    if (D.markP2) {
      if (!l[D.target]) { D.history.pop(); fg.message($('d-message'), `mark ${D.target}'s grasp before its p2`, 'error'); return; }
      l[D.target].p2 = [p.x, p.y];
      redraw();
      return;
    }
    const target = D.target, stem = D.stem;  // the probe answers later, perhaps after a key changed them
    const previous = l[target];
    l[target] = { x: p.x, y: p.y, angle: previous ? previous.angle : 0, width: previous ? previous.width : 40 };
    D.drag = { x: p.x, y: p.y, target, stem };
    redraw();
    try {
      const pr = await fg.get('/api/probe', { root: D.root, path: D.path, stem, x: p.x.toFixed(2), y: p.y.toFixed(2) });
      (D.probes[stem] = D.probes[stem] || {})[target] = pr;
      const g = D.labels[stem] && D.labels[stem][target];
      if (g) g.width = clampWidth(g.width, pr);
      if (pr.object) {
        $(`d-${target}-object`).value = pr.object.id;
        $(`d-${target}-family`).value = pr.object.family;
        if (pr.object.part) $(`d-${target}-part`).value = pr.object.part;
      }
      redraw();
    } catch (e) { fg.message($('d-message'), e.message, 'error'); }
    listShots();
  }
  function onMove(ev) {
    if (!D.drag) return;
    const p = imagePoint(ev), dx = p.x - D.drag.x, dy = p.y - D.drag.y, d = Math.hypot(dx, dy);
    if (d < 3) return;  // a click, not a drag: keep the angle and opening
    const g = D.labels[D.drag.stem][D.drag.target];
    g.angle = ((Math.atan2(-dy, dx) * 180 / Math.PI) % 180 + 180) % 180;
    g.width = clampWidth(2 * d, probe(D.drag.stem, D.drag.target));
    redraw();
  }
  function onRelease() { if (D.drag) { D.drag = null; redraw(); listShots(); } }

  function nudge(dAngle, dWidth) {
    const g = (D.labels[D.stem] || {})[D.target];
    if (!g) return;
    remember();
    g.angle = ((g.angle + dAngle) % 180 + 180) % 180;
    g.width = clampWidth(g.width + dWidth, probe(D.stem, D.target));
    redraw();
  }

  async function save() {
    const msg = $('d-message');
    if (!D.order.length) { fg.message(msg, 'mark o1 and o2 on at least one frame first', 'error'); return; }
    const target = (t) => ({ object: $(`d-${t}-object`).value.trim(), family: $(`d-${t}-family`).value.trim(),
                              part: $(`d-${t}-part`).value.trim() || 'demonstrated', point: 0 });
    const round = (v) => Math.round(v * 100) / 100;
    const grasp = (g) => ({ x: round(g.x), y: round(g.y), angle: round(g.angle) % 180, width: round(g.width), p2: g.p2 ? g.p2.map(round) : null });
    const body = {
      source: { root: D.root, path: D.path }, name: $('d-name').value.trim(), split: $('d-split').value, clutter: $('d-clutter').value,
      targets: [target('o1'), target('o2')],
      shots: D.order.map((s) => ({ stem: s, o1: grasp(D.labels[s].o1), o2: grasp(D.labels[s].o2) })),
    };
    fg.message(msg, 'saving…');
    try {
      const r = await fg.post('/api/support', body);
      fg.message(msg, `saved ${r.saved} in the output folder: dataset check ${r.check}`, 'ok');
      document.dispatchEvent(new CustomEvent('fg-saved', { detail: { root: r.root, path: r.saved } }));
    } catch (e) {
      fg.message(msg, e.message + (e.body && e.body.problems ? '\n' + e.body.problems.join('\n') : ''), 'error');
    }
  }

  function onKey(ev) {
    if ($('page-demonstrate').hidden) return;
    const typing = ['INPUT', 'SELECT', 'TEXTAREA'].includes(document.activeElement.tagName);
    if ((ev.ctrlKey || ev.metaKey) && ev.key === 's') { ev.preventDefault(); save(); return; }
    if (typing) return;
    if ((ev.ctrlKey || ev.metaKey) && ev.key === 'z') { ev.preventDefault(); undo(); return; }
    const k = ev.key;
    if (k === '1' || k === '2') { D.target = 'o' + k; D.markP2 = false; }
    else if (k === 'p') D.markP2 = !D.markP2;
    else if (k === 'a') nudge(5, 0); else if (k === 'd') nudge(-5, 0);
    else if (k === 'w') nudge(0, 2); else if (k === 's') nudge(0, -2);
    else if (k === 'n') stepFrame(1); else if (k === 'b') stepFrame(-1);
    else if (k === '+' || k === '=') setZoom(D.zoom * 1.25); else if (k === '-') setZoom(D.zoom / 1.25);
    else if (k === '0') setZoom(1);
    else return;
    ev.preventDefault(); redraw();
  }

  document.addEventListener('fg-config', () => {
    fg.fillRoots($('d-root'));
    $('d-root').addEventListener('change', () => openFolder(Number($('d-root').value), ''));
    openFolder(0, '');
  });
  $('d-canvas').addEventListener('mousedown', onPress);
  window.addEventListener('mousemove', onMove);
  window.addEventListener('mouseup', onRelease);
  $('d-viewer').addEventListener('wheel', (ev) => { if (ev.ctrlKey) { ev.preventDefault(); setZoom(D.zoom * (ev.deltaY < 0 ? 1.25 : 0.8)); } }, { passive: false });
  document.addEventListener('keydown', onKey);
  for (const b of document.querySelectorAll('button.mode'))
    b.addEventListener('click', () => { if (b.dataset.mode === 'p2') D.markP2 = !D.markP2; else { D.target = b.dataset.mode; D.markP2 = false; } redraw(); });
  $('d-zoom-in').addEventListener('click', () => setZoom(D.zoom * 1.25));
  $('d-zoom-out').addEventListener('click', () => setZoom(D.zoom / 1.25));
  $('d-zoom-one').addEventListener('click', () => setZoom(1));
  $('d-undo').addEventListener('click', undo);
  $('d-save').addEventListener('click', save);
  window.fgDemonstrate = D;  // for tests and the console
})();
