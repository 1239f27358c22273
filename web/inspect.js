// The Inspect page: adapt a policy on a support set, show its maps and grasps over a query.
'use strict';
(() => {
  const $ = (id) => document.getElementById(id);

  async function loadStems() {
    const sel = $('i-query-stem'); sel.innerHTML = '';
    const path = $('i-query-path').value.trim();
    try {
      const l = await fg.get('/api/list', { root: $('i-query-root').value, path });
      for (const f of (l.recording ? l.recording.frames : [])) {
        const o = document.createElement('option'); o.textContent = f.stem; sel.appendChild(o);
      }
      if (!l.recording) fg.message($('i-message'), l.not_recording, 'error');
    } catch (e) { fg.message($('i-message'), e.message, 'error'); }
  }

  function approachLine(a) {
    if (!a) return '';
    const legs = (a.legs || []).map((l) => l.name).join(' → ');
    return `<div class="hint approach">UR5 approach to o${(a.branch ?? 0) + 1}: ${a.status}` +
      (a.status === 'success' ? ` (${legs}; TCP path ${a.tcp_path_m.toFixed(2)} m, planned in ${(a.planning_s * 1000).toFixed(0)} ms)` : `: ${a.reason}`) + '</div>';
  }

  function card(r) {
    const div = document.createElement('div');
    div.className = 'card';
    const views = [['grasps', r.overlay]];
    if (r.approach && r.approach.image) views.push(['approach', r.approach.image]);
    for (const b of r.branches)
      for (const [k, name] of [['heat', 'confidence'], ['orientation', 'angle'], ['width', 'opening']])
        views.push([`o${b.branch + 1} ${name}`, b[k]]);
    div.innerHTML = `<h3>${r.policy}</h3><div class="hint">${r.encoding}, maps ${r.map_size[0]}×${r.map_size[1]};
      adapt ${(r.adapt_s * 1000).toFixed(0)} ms, predict ${(r.predict_s * 1000).toFixed(0)} ms</div>${approachLine(r.approach)}
      <div class="views"></div>`;
    const img = document.createElement('img');
    img.className = 'overlay'; img.alt = r.policy + ' maps';
    const bar = div.querySelector('.views');
    for (const [label, src] of views) {
      const b = document.createElement('button');
      b.textContent = label;
      b.addEventListener('click', () => { img.src = src; for (const x of bar.children) x.classList.toggle('active', x === b); });
      bar.appendChild(b);
    }
    div.appendChild(img);
    ([...bar.children].find((b) => b.textContent === 'o1 confidence') || bar.children[0]).click();
    const rows = r.grasps.map((g) => `<tr><td>o${g.branch + 1}</td><td>${g.x.toFixed(1)}</td><td>${g.y.toFixed(1)}</td>
      <td>${g.angle.toFixed(1)}</td><td>${g.width.toFixed(1)}</td><td>${g.score.toFixed(3)}</td>
      <td>${g.robot.x.toFixed(3)}, ${g.robot.y.toFixed(3)}, ${g.robot.z.toFixed(3)}</td><td>${(g.robot.width_m * 1000).toFixed(1)}</td></tr>`);
    div.insertAdjacentHTML('beforeend', `<table><tr><th>branch</th><th>x</th><th>y</th><th>angle °</th><th>width px</th>
      <th>score</th><th>robot x, y, z (m)</th><th>width mm</th></tr>${rows.join('')}</table>`);
    const close = document.createElement('button');
    close.textContent = 'remove'; close.addEventListener('click', () => div.remove());
    div.appendChild(close);
    return div;
  }

  async function run() {
    const msg = $('i-message');
    const body = {
      policy: $('i-policy').value,
      shots: Number($('i-shots').value),
      support: { root: Number($('i-support-root').value), path: $('i-support-path').value.trim() },
      query: { root: Number($('i-query-root').value), path: $('i-query-path').value.trim(), stem: $('i-query-stem').value },
    };
    const task = $('i-support-task').value.trim();
    if (task) body.support.task = task;
    fg.message(msg, `adapting ${body.policy}…`);
    try {
      const r = await fg.post('/api/inspect', body);
      $('i-results').appendChild(card(r));
      fg.message(msg, `${r.policy}: ${r.grasps.length} grasp(s) decoded`, 'ok');
    } catch (e) { fg.message(msg, e.message, 'error'); }
  }

  document.addEventListener('fg-config', () => {
    fg.fillRoots($('i-support-root')); fg.fillRoots($('i-query-root'));
    $('i-support-root').value = fg.config.out;
    const sel = $('i-policy');
    for (const p of fg.config.policies) {
      const o = document.createElement('option'); o.value = p.label; o.textContent = `${p.label} (${p.plugin} + ${p.decoder})`; sel.appendChild(o);
    }
    if (!fg.config.policies.length) fg.message($('i-message'), 'no policies: start fewgrasp serve with --policies FILE', 'error');
  });
  document.addEventListener('fg-saved', (ev) => { $('i-support-root').value = ev.detail.root; $('i-support-path').value = ev.detail.path; });
  $('i-query-path').addEventListener('change', loadStems);
  $('i-query-root').addEventListener('change', loadStems);
  $('i-run').addEventListener('click', run);
})();
