// The studio page (docs/studio.md): the design's linkage in the 3-D view (report/view3d.js),
// a picked point dragged or typed, each move sent to the server (one request in flight, the
// latest move waiting), every chosen channel redrawn from the answer. Undo and redo keep whole
// designs. window.studio is what the browser test and the benchmark read.
(function () {
  'use strict';
  const token = new URLSearchParams(location.search).get('token');
  const $ = id => document.getElementById(id);
  const AXLE_COLOUR = {front: '#1f5fa8', rear: '#e07b00'}, VEHICLE_COLOUR = '#444444';
  const CORNERS = {fl: ['front', false], fr: ['front', true], rl: ['rear', false], rr: ['rear', true]};

  let state = null;       // the current design's answer: {header, values}
  let design = null;      // its points, model-file coordinates: {key: [x, y, z]}
  const overlays = [];    // designs kept for comparison: {label, header, values}; [0] the opened one
  const undo = [], redo = [];
  let view = null, selected = null, dragStart = null;
  let busy = false, waiting = null, watched = 0;   // one request in flight; the newest move waits
  const timings = [];     // per answered move: ms from the pointer event to the curves drawn, and the server's
  let chosen = ['camber', 'toe', 'roll_centre_z'];
  const xChoice = {};     // per motion: 'input', 'wheel travel' or 'rack travel'

  function say(text, kind) {
    const m = $('message');
    m.textContent = text || '';
    m.className = text ? kind || 'info' : '';
  }

  // The answer's body (studio/session.hpp encode): header length, header, padding, doubles.
  function decode(buffer) {
    const n = new DataView(buffer).getUint32(0, true);
    const header = JSON.parse(new TextDecoder().decode(new Uint8Array(buffer, 4, n)));
    return {header, values: new Float64Array(buffer, Math.ceil((4 + n) / 8) * 8)};
  }
  async function call(path, body) {
    const init = {headers: {'X-Hardpoint-Token': token}};
    if (body !== undefined)
      Object.assign(init, {method: 'POST', body: JSON.stringify(body), headers: {'X-Hardpoint-Token': token, 'Content-Type': 'application/json'}});
    const r = await fetch(path, init);
    const timing = /dur=([0-9.]+)/.exec(r.headers.get('Server-Timing') || '');
    const type = r.headers.get('Content-Type') || '';
    const out = {ok: r.ok, status: r.status, server: timing ? +timing[1] : NaN};
    if (type.startsWith('application/octet-stream')) Object.assign(out, decode(await r.arrayBuffer()));
    else if (type.startsWith('application/json')) out.json = await r.json();
    else out.text = await r.text();
    return out;
  }
  const failure = r => (r.json && r.json.error) || r.text || ('HTTP ' + r.status);

  // A sweep's column as an array; null when the sweep has no such column.
  function column(answer, motion, name) {
    const s = answer.header.sweeps.find(q => q.motion === motion);
    const c = s ? s.columns.indexOf(name) : -1;
    if (c < 0) return null;
    const out = new Array(s.rows), width = s.columns.length;
    for (let i = 0; i < s.rows; ++i) out[i] = answer.values[s.offset + i * width + c];
    return out;
  }
  function unit(motion, name) {
    const s = state.header.sweeps.find(q => q.motion === motion);
    return s ? s.units[s.columns.indexOf(name)] || '' : '';
  }
  // A result column's channel and where: "camber_fl" -> ["camber", "fl"].
  function split(name) {
    const m = /^(.*)_(fl|fr|rl|rr|front|rear)$/.exec(name);
    return m ? [m[1], m[2]] : [name, ''];
  }
  const isPosition = name => /_(fl|fr|rl|rr)_[xyz]$/.test(name);

  // The x values of one series: the swept input, the corner's wheel travel (wheel centre z
  // from its static value) or its axle's rack travel.
  function xValues(answer, motion, where) {
    const s = answer.header.sweeps.find(q => q.motion === motion);
    const choice = xChoice[motion] || 'input';
    if (choice === 'input') return column(answer, motion, s.columns[0]);
    const corner = where in CORNERS ? where : where === 'rear' ? 'rl' : 'fl';
    if (choice === 'wheel travel') {
      const z = column(answer, motion, 'wheel_centre_z_' + corner), input = column(answer, motion, s.columns[0]);
      if (!z) return null;
      const rest = z[input.reduce((b, v, k) => Math.abs(v) < Math.abs(input[b]) ? k : b, 0)];
      return z.map(v => v - rest);
    }
    return column(answer, motion, 'rack_travel_' + CORNERS[corner][0]) || column(answer, motion, 'rack_travel_front');
  }

  // ---- curves -------------------------------------------------------------------------------
  function ticks(lo, hi, n) {
    const span = hi - lo || Math.abs(hi) || 1, raw = span / n, mag = Math.pow(10, Math.floor(Math.log10(raw)));
    const step = [1, 2, 5, 10].map(f => f * mag).find(s => s >= raw);
    const out = [];
    for (let v = Math.ceil(lo / step) * step; v <= hi + 1e-9 * span; v += step) out.push(Math.abs(v) < 1e-12 * span ? 0 : v);
    return out;
  }
  const fmt = v => Math.abs(v) >= 1e4 || (Math.abs(v) < 1e-3 && v !== 0) ? v.toExponential(2) : +v.toPrecision(5) + '';

  // One plot: the channel over the motion's x, every design; returns what hover needs.
  function plot(canvas, motion, channel) {
    const series = [];
    const add = (answer, alpha, label) => {
      const s = answer.header.sweeps.find(q => q.motion === motion);
      if (!s) return;
      for (const name of s.columns) {
        const [base, where] = split(name);
        if (base !== channel || isPosition(name)) continue;
        const x = xValues(answer, motion, where), y = column(answer, motion, name);
        if (!x) continue;
        const [axle, right] = CORNERS[where] || [where, false];
        series.push({name, label, x, y, alpha, colour: AXLE_COLOUR[axle] || VEHICLE_COLOUR, dash: right ? [6, 4] : []});
      }
    };
    overlays.forEach(o => add(o, 0.35, o.label));
    add(state, 1, 'current');
    // A canvas keeps its backing store while its size stays (resizing reallocates it).
    const w = canvas.clientWidth || 300, h = canvas.clientHeight || 190;
    if (canvas.width !== w) canvas.width = w;
    if (canvas.height !== h) canvas.height = h;
    const ctx = canvas.getContext('2d');
    ctx.clearRect(0, 0, w, h);
    const box = {l: 46, r: w - 8, t: 18, b: h - 30};
    let xl = Infinity, xh = -Infinity, yl = Infinity, yh = -Infinity;
    for (const s of series) s.x.forEach((v, i) => {
      if (!isFinite(v) || !isFinite(s.y[i])) return;
      xl = Math.min(xl, v), xh = Math.max(xh, v), yl = Math.min(yl, s.y[i]), yh = Math.max(yh, s.y[i]);
    });
    ctx.font = '11px sans-serif';
    ctx.fillStyle = '#222';
    const u = unit(motion, series.length ? series[series.length - 1].name : channel);
    ctx.fillText(channel + (u ? ' [' + u + ']' : '') + ' — ' + motion, box.l, 12);
    if (!isFinite(xl)) { ctx.fillText('no such channel in this sweep', box.l, h / 2); return {series: [], box}; }
    if (yh - yl < 1e-9 * Math.max(1, Math.abs(yh))) yl -= 0.5, yh += 0.5;
    const pad = 0.05 * (yh - yl);
    yl -= pad, yh += pad;
    const X = v => box.l + (v - xl) / (xh - xl || 1) * (box.r - box.l), Yp = v => box.b - (v - yl) / (yh - yl) * (box.b - box.t);
    ctx.strokeStyle = '#e6e6e6';
    ctx.lineWidth = 1;
    ctx.fillStyle = '#555';
    for (const t of ticks(yl, yh, 4)) {
      ctx.beginPath(); ctx.moveTo(box.l, Yp(t)); ctx.lineTo(box.r, Yp(t)); ctx.stroke();
      ctx.fillText(fmt(t), 2, Yp(t) + 4);
    }
    for (const t of ticks(xl, xh, 5)) {
      ctx.beginPath(); ctx.moveTo(X(t), box.t); ctx.lineTo(X(t), box.b); ctx.stroke();
      ctx.fillText(fmt(t), X(t) - 10, box.b + 13);
    }
    const s0 = state.header.sweeps.find(q => q.motion === motion);
    const xu = (xChoice[motion] || 'input') === 'input' ? s0.label : (xChoice[motion] + ' [mm]');
    ctx.fillText(xu, box.r - ctx.measureText(xu).width, h - 3);
    ctx.strokeStyle = '#999';
    ctx.strokeRect(box.l, box.t, box.r - box.l, box.b - box.t);
    for (const s of series) {
      ctx.globalAlpha = s.alpha;
      ctx.strokeStyle = s.colour;
      ctx.lineWidth = s.alpha < 1 ? 1.2 : 1.8;
      ctx.setLineDash(s.dash);
      ctx.beginPath();
      let pen = false;
      s.x.forEach((v, i) => {
        if (!isFinite(v) || !isFinite(s.y[i])) { pen = false; return; }
        pen ? ctx.lineTo(X(v), Yp(s.y[i])) : ctx.moveTo(X(v), Yp(s.y[i]));
        pen = true;
      });
      ctx.stroke();
    }
    ctx.setLineDash([]);
    ctx.globalAlpha = 1;
    return {series, box, X, Yp, motion, channel};
  }

  let drawnPlots = [];
  function drawCurves() {
    const motions = state.header.sweeps.map(s => s.motion);
    const plots = $('plots');
    plots.style.setProperty('--columns', motions.length);
    const want = chosen.length * motions.length;
    while (plots.children.length > want) plots.lastChild.remove();
    while (plots.children.length < want) {
      const c = document.createElement('canvas');
      c.addEventListener('mousemove', hover);
      plots.appendChild(c);
    }
    drawnPlots = [];
    chosen.forEach((channel, i) => motions.forEach((motion, j) => {
      const c = plots.children[i * motions.length + j];
      const p = plot(c, motion, channel);
      c.dataset.index = drawnPlots.length;
      drawnPlots.push(p);
    }));
  }
  // The readout: the nearest point of the current design's curves, with its unit.
  function hover(ev) {
    const p = drawnPlots[+ev.target.dataset.index];
    if (!p || !p.series.length) return;
    const r = ev.target.getBoundingClientRect(), mx = ev.clientX - r.left, my = ev.clientY - r.top;
    let best = null, bestD = Infinity;
    for (const s of p.series) s.x.forEach((v, i) => {
      const d = Math.hypot(p.X(v) - mx, p.Yp(s.y[i]) - my);
      if (d < bestD && isFinite(d)) best = [s, i], bestD = d;
    });
    if (!best) return;
    const [s, i] = best, input = state.header.sweeps.find(q => q.motion === p.motion);
    $('readout').textContent = `${s.label}: ${s.name} = ${fmt(s.y[i])} ${unit(p.motion, s.name)}  at ` +
      `${(xChoice[p.motion] || 'input') === 'input' ? input.label : xChoice[p.motion] + ' [mm]'} = ${fmt(s.x[i])}`;
  }

  function chooser() {
    const names = new Set();
    for (const s of state.header.sweeps) for (const c of s.columns.slice(1)) if (!isPosition(c)) names.add(split(c)[0]);
    const select = $('channels');
    if (select.options.length !== names.size) {
      select.innerHTML = '';
      for (const n of [...names].sort()) select.add(new Option(n, n, false, chosen.includes(n)));
    }
    chosen = chosen.filter(n => names.has(n));
    const axes = $('axes');
    if (!axes.children.length)
      for (const s of state.header.sweeps) {
        const l = document.createElement('label');
        l.textContent = s.motion + ' against ';
        const sel = document.createElement('select');
        const options = ['input'];
        if (s.columns.includes('wheel_centre_z_fl')) options.push('wheel travel');
        if (s.columns.some(c => c.startsWith('rack_travel_'))) options.push('rack travel');
        for (const o of options) sel.add(new Option(o === 'input' ? s.label : o, o));
        sel.addEventListener('change', () => { xChoice[s.motion] = sel.value; drawCurves(); });
        l.appendChild(sel);
        axes.appendChild(l);
      }
  }

  // ---- the 3-D view, the picked point, the study --------------------------------------------
  const groundZ = () => state.header.ground_z;
  const leftOf = key => state.header.mirrors[key];
  function animations() {
    const list = [state.header.animation].concat(overlays.map(o => Object.assign({}, o.header.animation, {label: o.label})));
    list[0] = Object.assign({}, list[0], {label: 'current'});
    return list;
  }
  let drawnRegions = '';
  function drawView(rendered) {
    const list = animations();
    if (!view) {
      view = hardpointView3d($('hp3d'), [{input: 'static', designs: list}], {
        editable: true,
        canEdit: key => key in design || !!leftOf(key),
        describe: (key, world, index) => {
          const z = world[2] + groundZ();
          return key + (index ? ' (' + overlays[index - 1].label + ')' : '') + '\n' +
            [world[0], world[1], z].map(v => v.toFixed(2)).join(', ') + ' mm (model file)' +
            (leftOf(key) ? '\nfollows ' + leftOf(key) + ', mirrored' : '');
        },
        onSelect: key => { pick(key); },
        onDrag: dragged,
      });
    } else view.setDesigns(list, rendered);
    const regions = state.header.study ? JSON.stringify(state.header.study.regions) : '';
    if (regions !== drawnRegions) {
      drawnRegions = regions;
      view.setRegions(state.header.study ? state.header.study.regions : []);
    }
  }
  function pick(key) {
    selected = key;
    view.select(key);
    showPoint();
  }
  function showPoint() {
    if (!selected) return;
    const own = leftOf(selected);
    const p = own ? mirror(design[own]) : design[selected];
    $('point-name').textContent = selected;
    ['px', 'py', 'pz'].forEach((id, i) => { $(id).value = +p[i].toFixed(4); });
    $('apply').disabled = false;
    $('point-note').textContent = own ? 'mirrors ' + own + ' (a symmetric axle): moving it moves both' :
      (mirrorOf(selected) ? 'its mirror image ' + mirrorOf(selected) + ' follows' : '');
  }
  const mirror = p => [p[0], -p[1], p[2]];
  const mirrorOf = key => Object.keys(state.header.mirrors).find(k => state.header.mirrors[k] === key);

  // The design with `key` at `file` (model-file coordinates): a mirrored point moves its own.
  function moved(key, file) {
    const next = Object.assign({}, design);
    if (leftOf(key)) next[leftOf(key)] = mirror(file);
    else next[key] = file;
    return next;
  }
  // A drag moves the point from where the design had it by the view's move: the coordinates
  // the constraint holds stay exactly as they were.
  function dragged(key, move, phase, ev) {
    if (!dragStart) dragStart = design;
    const own = leftOf(key), from = own ? mirror(dragStart[own]) : dragStart[key];
    const next = moved(key, from.map((v, i) => v + move[i]));
    const start = dragStart;
    if (phase === 'end') dragStart = null;
    send(next, ev ? ev.timeStamp : performance.now(), phase === 'end' ? start : null);
  }
  function remember(previous) {
    undo.push(previous);
    redo.length = 0;
    buttons();
  }
  function buttons() {
    $('undo').disabled = !undo.length;
    $('redo').disabled = !redo.length;
  }

  // The study's panel: its table made once per study (and opened design), its numbers and the
  // region messages set with every move.
  let panelKey = null;
  function studyPanel() {
    const s = state.header.study, el = $('study');
    if (!s) { el.innerHTML = ''; return; }
    const esc = t => String(t).replace(/[&<>"]/g, c => '&#' + c.charCodeAt(0) + ';');
    const start = overlays.length && overlays[0].header.study;
    const key = s.file + (s.objectives || []).map(o => o.name).join() + (start && start.overall);
    if (key !== panelKey) {
      panelKey = key;
      let html = `<div><b>study</b> ${esc(s.name)} <span class="dim">${esc(s.file)}</span></div><div id="study-notes"></div>`;
      if (s.objectives) {
        html += `<div class="overall">overall fitness <b id="overall"></b>` +
          (start && start.overall !== undefined ? ` <span class="dim">(opened: ${fmt(start.overall)})</span>` : '') + '</div>';
        html += '<table><tr><th>objective</th><th>motion</th><th>channel</th><th>fitness</th><th>share %</th><th>opened</th></tr>';
        s.objectives.forEach((o, i) => {
          const was = start && start.objectives ? start.objectives[i].fitness : NaN;
          html += `<tr><td>${esc(o.name)}</td><td>${esc(o.motion)}</td><td>${esc(o.channel)} [${esc(o.unit)}]</td>` +
            `<td id="fitness-${i}"></td><td id="share-${i}"></td><td class="dim">${isFinite(was) ? fmt(was) : ''}</td></tr>`;
        });
        html += '</table>';
      }
      el.innerHTML = html;
    }
    let notes = '';
    for (const r of s.regions.filter(r => r.violated && !r.exclude))
      notes += `<div class="violation">${esc(r.point)} (${esc(r.axle)}, ${esc(r.corner)}) is outside its ${r.hard ? 'hard' : 'soft'} design region</div>`;
    if (s.error) notes += `<div class="violation">${esc(s.error)}</div>`;
    if ($('study-notes').innerHTML !== notes) $('study-notes').innerHTML = notes;
    if (!s.objectives || !$('overall')) return;
    $('overall').textContent = fmt(s.overall);
    s.objectives.forEach((o, i) => {
      $('fitness-' + i).textContent = fmt(o.fitness);
      $('share-' + i).textContent = o.share.toFixed(1);
    });
  }
  let overlayKey = null;
  function overlayList() {
    const el = $('overlays'), key = overlays.map(o => o.label).join('\n');
    if (key === overlayKey) return;
    overlayKey = key;
    el.innerHTML = overlays.length ? '<b>compared</b> (faint curves, dashed linkage): ' : '';
    overlays.forEach((o, i) => {
      const b = document.createElement('button');
      b.textContent = o.label + (i ? ' ×' : '');
      b.title = i ? 'stop comparing' : 'the design as opened';
      if (i) b.addEventListener('click', () => { overlays.splice(i, 1); redraw(); });
      el.appendChild(b);
    });
  }

  // The curves first, then the panels; the 3-D view in the next animation frame (rendered()).
  function redraw(rendered) {
    $('title').textContent = state.header.name;
    $('file').textContent = state.header.file;
    chooser();
    drawCurves();
    studyPanel();
    overlayList();
    showPoint();
    drawView(rendered);
  }
  function adopt(answer) {
    state = answer;
    design = answer.header.points;
    if (!overlays.length) overlays.push({label: 'opened', header: answer.header, values: answer.values});
    if (!$('save-path').value) $('save-path').value = answer.header.file.replace(/(\.ya?ml)?$/, '-studio.yaml');
  }

  // ---- talking to the server ----------------------------------------------------------------
  // `previous`: the design to return to with undo, once this one is accepted (a drag's moves
  // share the one of its start).
  function send(points, since, previous) {
    waiting = {points, since, previous: previous || (waiting && waiting.previous)};
    if (!busy) next();
  }
  async function next() {
    const job = waiting;
    waiting = null;
    if (!job) return;
    busy = true;
    try {
      const sent = performance.now();
      const r = await call('api/evaluate', {base: state.header.revision, points: job.points});
      const answered = performance.now();
      if (r.ok) {
        if (job.previous) remember(job.previous);
        adopt(r);
        // Timings of the move (the benchmark's): from the pointer event to the curves and
        // panels drawn, and to the 3-D view drawn; the request's round trip, the server's time.
        const t = {server: r.server, input: sent - job.since, request: answered - sent};
        redraw(() => { t.view = performance.now() - job.since; });
        t.total = performance.now() - job.since;
        t.page = performance.now() - answered;
        timings.push(t);
        if (state.header.file_error) say(state.header.file_error, 'error');
        else say('');
      } else if (r.status === 409) {
        say(failure(r), 'error');
        await reload();
      } else {
        if (job.previous && job.previous !== design) remember(job.previous);   // a drag's earlier moves
        say(failure(r) + ' — the last good design stays', 'error');
        redraw();   // the dragged point back where the last good design has it
      }
    } catch (e) {
      say('the studio server does not answer (' + e.message + '): is it still running?', 'error');
    }
    busy = false;
    if (waiting) next();
  }
  async function reload() {
    const r = await call('api/state');
    if (!r.ok) { say(failure(r), 'error'); return; }
    adopt(r);
    redraw();
  }
  // The model file edited elsewhere, or another tab's move: the page follows.
  async function watch() {
    if (!busy && !waiting && !dragStart) {
      try {
        const r = await call('api/status');
        if (r.ok && r.json.revision !== state.header.revision) {
          const previous = design;
          await reload();
          remember(previous);
          say('the design changed outside this page (the model file, or another tab): showing it', 'info');
        } else if (r.ok && r.json.file_error) say(r.json.file_error, 'error');
      } catch (e) {
        say('the studio server does not answer: is it still running?', 'error');
      }
    }
    ++watched;
    setTimeout(watch, 500);
  }

  // ---- controls -----------------------------------------------------------------------------
  $('undo').addEventListener('click', () => { if (undo.length) { redo.push(design); send(undo.pop(), performance.now()); buttons(); } });
  $('redo').addEventListener('click', () => { if (redo.length) { undo.push(design); send(redo.pop(), performance.now()); buttons(); } });
  document.addEventListener('keydown', ev => {
    if (ev.target.tagName === 'INPUT' && ev.target.type !== 'radio') return;
    if ((ev.ctrlKey || ev.metaKey) && ev.key === 'z') { $('undo').click(); ev.preventDefault(); }
    else if ((ev.ctrlKey || ev.metaKey) && ev.key === 'y') { $('redo').click(); ev.preventDefault(); }
    else if (['x', 'y', 'z', 'v'].includes(ev.key)) {
      const value = ev.key === 'v' ? 'view' : ev.key;
      document.querySelector(`input[name=constraint][value=${value}]`).click();
    }
  });
  document.querySelectorAll('input[name=constraint]').forEach(r => r.addEventListener('change', () => view && view.setConstraint(r.value)));
  function typed() {
    if (!selected) return;
    const v = ['px', 'py', 'pz'].map(id => Number($(id).value.trim() === '' ? NaN : $(id).value));
    if (v.some(x => !isFinite(x))) { say('type three numbers (mm) for x, y and z', 'error'); return; }
    send(moved(selected, v), performance.now(), design);
  }
  $('apply').addEventListener('click', typed);
  ['px', 'py', 'pz'].forEach(id => $(id).addEventListener('keydown', ev => { if (ev.key === 'Enter') typed(); }));
  $('channels').addEventListener('change', () => {
    chosen = [...$('channels').selectedOptions].map(o => o.value);
    drawCurves();
  });
  $('keep').addEventListener('click', () => {
    overlays.push({label: 'kept ' + overlays.length, header: state.header, values: state.values});
    redraw();
  });
  $('save').addEventListener('click', async () => {
    const path = $('save-path').value.trim();
    const r = await call('api/save', {path, overwrite: $('overwrite').checked});
    if (!r.ok) { say(failure(r), 'error'); return; }
    say('saved ' + r.json.saved, 'info');
    overlays.push({label: r.json.saved.split('/').pop(), header: state.header, values: state.values});
    $('overwrite').checked = false;
    redraw();
  });

  window.studio = {
    timings,
    busy: () => busy || !!waiting || (view && view.pending()),
    state: () => state,
    design: () => design,
    column: (motion, name) => state && column(state, motion, name),
    view: () => view,
    pick,
    message: () => $('message').textContent,
    watched: () => watched,
    dragging: () => !!dragStart,
  };
  reload().then(() => {
    window.studio.ready = true;
    watch();
  }).catch(e => say('cannot load the design: ' + e.message, 'error'));
})();
