// The 3-D view of hardpoint's pages (simulate --plot, the report, the studio), drawn with
// three.js (report/vendor/three, served or inlined with the page: nothing is fetched).
// hardpointView3d(root, sweeps, options) draws sweeps[s].designs[d] (report/view3d.hpp's
// Animation as JSON) into root's .hp3d-stage element: design 0 as solid bodies, a compared
// design as dashed lines in the same colours; links are coloured by the body they belong to,
// springs and dampers are drawn as such, the ground is a grid at z = 0. Left drag orbits,
// right drag pans, the wheel zooms at the cursor. With options.editable a point of design 0
// is picked and dragged along an axis, in a plane or in the view plane: options.onSelect(key),
// options.onDrag(key, move from where the drag started (mm), 'move' or 'end', event);
// docs/report.md and docs/studio.md describe it.
(function () {
  'use strict';
  const T = window.THREE;

  // The body a link belongs to, from its two point names (corner suffix removed); the first
  // rule that matches wins, so a body the view does not know is still drawn ("other").
  const BODIES = [
    ['push/pull rod', '#ff7f0e', 5, (a, b) => a.endsWith('RodPnt') && b.endsWith('RodPnt')],
    ['lower arm', '#1f77b4', 6, (a, b) => a.startsWith('LOWA_') || b.startsWith('LOWA_')],
    ['upper arm', '#2ca02c', 6, (a, b) => a.startsWith('UPPA_') || b.startsWith('UPPA_')],
    ['tie rod', '#d62728', 5, (a, b) => a.includes('Tie') && b.includes('Tie')],
    ['drop link', '#bcbd22', 4, (a, b) => /LnkPnt$/.test(a) !== /LnkPnt$/.test(b) && (a.endsWith('BarPnt') || b.endsWith('BarPnt'))],
    ['anti-roll bar', '#17becf', 7, (a, b) => /^(BARA_|TBAR_|CHAS_Bar|CHAS_Tbr)/.test(a) && /^(BARA_|TBAR_|CHAS_Bar|CHAS_Tbr)/.test(b)],
    ['rocker', '#9467bd', 7, (a, b) => /^(ROCK_|CHAS_RocAx)/.test(a) && /^(ROCK_|CHAS_RocAx)/.test(b)],
    ['lower arm', '#1f77b4', 6, (a, b) => a.includes('Low') && b.includes('Low')],
    ['upper arm', '#2ca02c', 6, (a, b) => a.includes('Upp') && b.includes('Upp')],
    ['strut', '#e377c2', 9, (a, b) => a.includes('StrPnt') && b.includes('StrPnt')],
    ['upright', '#8c564b', 8, (a, b) => a.startsWith('UPRI_') && b.startsWith('UPRI_')],
    ['other', '#555555', 5, () => true],
  ];
  const ELEMENT_COLOUR = {spring: '#e6a100', damper: '#444444'};
  const escapeHtml = s => String(s).replace(/[&<>"']/g, c => '&#' + c.charCodeAt(0) + ';');
  const bare = key => key.replace(/_(fl|fr|rl|rr)$/, '');
  const body = (a, b) => BODIES.find(r => r[3](bare(a), bare(b)));
  const VIEWS = {front: [1, 0, 0], side: [0, 1, 0], top: [0, -1e-4, 1], iso: [0.74, 0.52, 0.42]};
  const AXES = {x: [1, 0, 0], y: [0, 1, 0], z: [0, 0, 1]};
  const PLANE_NORMAL = {xy: 'z', yz: 'x', xz: 'y'};

  const v3 = a => new T.Vector3(a[0], a[1], a[2]);
  const at = (xyz, i) => new T.Vector3(xyz[3 * i], xyz[3 * i + 1], xyz[3 * i + 2]);
  const Y = new T.Vector3(0, 1, 0);
  // Places a unit object along +Y (0..1) from p to q.
  function span(obj, p, q, radius) {
    const d = new T.Vector3().subVectors(q, p), l = d.length();
    obj.position.copy(p);
    obj.quaternion.setFromUnitVectors(Y, l > 0 ? d.clone().divideScalar(l) : Y);
    obj.scale.set(radius, Math.max(l, 1e-6), radius);
  }
  // Unit shapes along +Y, radius 1 unless scaled: a tube, a spring's helix between two
  // straight ends (8 turns), a damper's body over the chassis-end 60 % and its rod.
  const tube = new T.CylinderGeometry(1, 1, 1, 10, 1).translate(0, 0.5, 0);
  function helix(radius) {
    const p = [0, 0, 0, 0, 0.1, 0];
    for (let i = 0; i <= 8 * 24; ++i) {
      const t = i / (8 * 24), a = t * 8 * 2 * Math.PI;
      p.push(radius * Math.cos(a), 0.1 + 0.8 * t, radius * Math.sin(a));
    }
    p.push(radius, 0.9, 0, 0, 0.9, 0, 0, 1, 0);
    return new T.BufferGeometry().setAttribute('position', new T.Float32BufferAttribute(p, 3));
  }

  function create(root, sweeps, options) {
    const opt = Object.assign({editable: false, canEdit: () => true, describe: null, onSelect: null, onDrag: null}, options || {});
    const stage = root.querySelector('.hp3d-stage');
    const tip = document.createElement('div');
    tip.className = 'hp3d-tip';
    tip.style.cssText = 'position:absolute;pointer-events:none;display:none;background:rgba(255,255,255,0.92);' +
      'border:1px solid #999;padding:2px 5px;font:12px sans-serif;white-space:pre;z-index:2';
    stage.style.position = 'relative';
    stage.appendChild(tip);
    let renderer;
    try {
      renderer = new T.WebGLRenderer({antialias: true, preserveDrawingBuffer: true});
    } catch (e) {
      stage.textContent = 'The 3-D view needs WebGL, which this browser does not offer.';
      return null;
    }
    const canvas = renderer.domElement;
    canvas.style.cssText = 'display:block;width:100%;height:100%;touch-action:none;cursor:grab';
    stage.insertBefore(canvas, tip);
    renderer.setPixelRatio(1);
    const scene = new T.Scene();
    scene.background = new T.Color('#ffffff');
    scene.add(new T.AmbientLight(0xffffff, 1.6));
    const sun = new T.DirectionalLight(0xffffff, 1.6);
    scene.add(sun);
    const camera = new T.OrthographicCamera(-1, 1, 1, -1, 1, 1e6);
    camera.up.set(0, 0, 1);
    const world = new T.Group(), ground = new T.Group(), marks = new T.Group();
    scene.add(ground, world, marks);

    let sweep = 0, step = 0, timer = null, designs = [], box = null, drag = null, selected = null, constraint = 'view';
    let regionGroup = null, queued = 0, later = null;

    // A design's drawing: meshes (design 0) or dashed lines (the others), rebuilt per sweep
    // and moved per step.
    function build(d, index) {
      const g = {d, index, group: new T.Group(), links: [], elements: [], wheels: [], points: null, lines: null};
      const solid = index === 0;
      const isElement = new Set((d.elements || []).flatMap(e => [e.from + ':' + e.to, e.to + ':' + e.from]));
      if (solid) {
        const materials = {};
        const material = c => materials[c] || (materials[c] = new T.MeshLambertMaterial({color: c}));
        for (const [a, b] of d.segments) {
          if (isElement.has(a + ':' + b)) continue;
          const r = body(d.points[a], d.points[b]);
          const m = new T.Mesh(tube, material(r[1]));
          m.userData = {a, b, radius: r[2], body: r[0]};
          g.links.push(m);
          g.group.add(m);
        }
        for (const e of d.elements || []) {
          const o = new T.Group();
          if (e.kind !== 'damper') o.add(new T.Line(helix(e.kind === 'coilover' ? 28 : 22), new T.LineBasicMaterial({color: ELEMENT_COLOUR.spring})));
          if (e.kind !== 'spring') {
            const dark = new T.MeshLambertMaterial({color: ELEMENT_COLOUR.damper});
            const bodyMesh = new T.Mesh(new T.CylinderGeometry(16, 16, 0.6, 14).translate(0, 0.7, 0), dark);
            const rod = new T.Mesh(new T.CylinderGeometry(5, 5, 0.5, 8).translate(0, 0.25, 0), dark);
            o.add(bodyMesh, rod);
          }
          o.userData = e;
          g.elements.push(o);
          g.group.add(o);
        }
      } else {
        const colours = [];
        for (const [a, b] of d.segments) {
          const c = new T.Color(body(d.points[a], d.points[b])[1]);
          colours.push(c.r, c.g, c.b, c.r, c.g, c.b);
        }
        const geometry = new T.BufferGeometry();
        geometry.setAttribute('position', new T.Float32BufferAttribute(new Float32Array(6 * d.segments.length), 3));
        geometry.setAttribute('color', new T.Float32BufferAttribute(colours, 3));
        g.lines = new T.LineSegments(geometry, new T.LineDashedMaterial({vertexColors: true, dashSize: 18, gapSize: 12}));
        g.group.add(g.lines);
      }
      for (const w of d.wheels) {
        const o = new T.Group();
        const tyre = new T.Mesh(new T.CylinderGeometry(w.diameter / 2, w.diameter / 2, w.width, 48, 1, true),
          new T.MeshLambertMaterial({color: '#222222', transparent: true, opacity: solid ? 0.16 : 0.06, side: T.DoubleSide, depthWrite: false}));
        o.add(tyre);
        const ring = [];
        for (let j = 0; j <= 64; ++j) ring.push(w.diameter / 2 * Math.cos(j * Math.PI / 32), 0, w.diameter / 2 * Math.sin(j * Math.PI / 32));
        for (const y of [-w.width / 2, w.width / 2]) {
          const l = new T.Line(new T.BufferGeometry().setAttribute('position', new T.Float32BufferAttribute(ring, 3)),
            new T.LineBasicMaterial({color: '#333333', transparent: true, opacity: solid ? 0.7 : 0.3}));
          l.position.y = y;
          o.add(l);
        }
        o.userData = w;
        g.wheels.push(o);
        g.group.add(o);
      }
      const pointGeometry = new T.BufferGeometry();
      pointGeometry.setAttribute('position', new T.Float32BufferAttribute(new Float32Array(3 * d.points.length), 3));
      g.points = new T.Points(pointGeometry, new T.PointsMaterial({color: solid ? '#111111' : '#777777', size: solid ? 6 : 4, sizeAttenuation: false}));
      g.group.add(g.points);
      return g;
    }

    // An orthonormal frame of a wheel carrier from its centre and two more of its points.
    function frame(xyz, w) {
      const c = at(xyz, w.centre), e1 = at(xyz, w.carrier[0]).sub(c).normalize();
      const e3 = new T.Vector3().crossVectors(e1, at(xyz, w.carrier[1]).sub(c)).normalize();
      return [e1, new T.Vector3().crossVectors(e3, e1), e3];
    }
    // The design's step with the input of design 0's step k (designs may have stopped early).
    function row(d, k) {
      const v = sweeps[sweep].designs[0].input[k];
      return d.input.findIndex(u => Math.abs(u - v) <= 1e-9 * (1 + Math.abs(v)));
    }
    function place(g) {
      const k = row(g.d, step);
      g.group.visible = k >= 0;
      if (k < 0) return;
      const xyz = g.d.xyz[k];
      for (const m of g.links) span(m, at(xyz, m.userData.a), at(xyz, m.userData.b), m.userData.radius);
      for (const o of g.elements) span(o, at(xyz, o.userData.from), at(xyz, o.userData.to), 1);
      for (const o of g.wheels) {
        const w = o.userData, f0 = frame(g.d.rest, w), f = frame(xyz, w);
        const a = new T.Vector3();
        f.forEach((e, i) => a.addScaledVector(e, v3(w.axis).dot(f0[i])));
        o.position.copy(at(xyz, w.centre));
        o.quaternion.setFromUnitVectors(Y, a.normalize());
      }
      if (g.lines) {
        const p = g.lines.geometry.attributes.position;
        g.d.segments.forEach(([a, b], i) => {
          p.setXYZ(2 * i, xyz[3 * a], xyz[3 * a + 1], xyz[3 * a + 2]);
          p.setXYZ(2 * i + 1, xyz[3 * b], xyz[3 * b + 1], xyz[3 * b + 2]);
        });
        p.needsUpdate = true;
        g.lines.computeLineDistances();
      }
      const p = g.points.geometry.attributes.position;
      p.array.set(xyz);
      p.needsUpdate = true;
      g.points.geometry.computeBoundingSphere();
    }

    function extent() {
      const b = new T.Box3();
      for (const d of sweeps[sweep].designs)
        for (const xyz of d.xyz)
          for (let i = 0; i + 2 < xyz.length; i += 3) b.expandByPoint(new T.Vector3(xyz[i], xyz[i + 1], xyz[i + 2]));
      b.expandByPoint(new T.Vector3(b.min.x, b.min.y, 0));
      return b;
    }
    function groundGrid() {
      ground.clear();
      const size = Math.ceil(Math.max(box.max.x - box.min.x, box.max.y - box.min.y, 1000) * 1.3 / 500) * 500;
      const grid = new T.GridHelper(size, size / 100, '#b0b0b0', '#e4e4e4');
      grid.rotation.x = Math.PI / 2;
      grid.position.set((box.min.x + box.max.x) / 2, (box.min.y + box.max.y) / 2, 0);
      ground.add(grid);
    }
    const aspect = () => canvas.clientWidth / Math.max(1, canvas.clientHeight);
    function frustum() {
      const r = Math.max(box.getSize(new T.Vector3()).length() / 2, 100);
      const h = r * 0.72;
      Object.assign(camera, {left: -h * aspect(), right: h * aspect(), top: h, bottom: -h, near: -20 * r, far: 20 * r});
      camera.updateProjectionMatrix();
      return r;
    }
    function setView(name) {
      const dir = VIEWS[name];
      if (!dir) return;
      const r = frustum(), c = box.getCenter(new T.Vector3());
      controls.target.copy(c);
      camera.position.copy(c).addScaledVector(v3(dir).normalize(), 4 * r);
      camera.zoom = 1;
      camera.updateProjectionMatrix();
      controls.update();
      render();
    }
    function resize() {
      const w = stage.clientWidth, h = stage.clientHeight;
      if (!w || !h) return;
      renderer.setSize(w, h, false);
      frustum();
      render();
    }

    // Axis triad, bottom left: X red, Y green, Z blue (its own small scene and camera).
    const triad = new T.Scene(), triadCamera = new T.OrthographicCamera(-1.4, 1.4, 1.4, -1.4, -10, 10);
    triad.add(new T.AxesHelper(1));
    function render() {
      sun.position.copy(camera.position).sub(controls.target).normalize();
      renderer.setScissorTest(false);
      renderer.setViewport(0, 0, canvas.width, canvas.height);
      renderer.render(scene, camera);
      triadCamera.position.copy(camera.position).sub(controls.target).normalize();
      triadCamera.up.copy(camera.up);
      triadCamera.quaternion.copy(camera.quaternion);
      renderer.autoClear = false;
      renderer.setViewport(8, 8, 70, 70);
      renderer.clearDepth();
      renderer.render(triad, triadCamera);
      renderer.autoClear = true;
    }

    // Canvas pixels of a world point (origin top left).
    function screen(p) {
      const q = p.clone().project(camera);
      return [(q.x + 1) / 2 * canvas.width, (1 - q.y) / 2 * canvas.height];
    }
    function pointer(ev) {
      const r = canvas.getBoundingClientRect();
      return [(ev.clientX - r.left) * canvas.width / r.width, (ev.clientY - r.top) * canvas.height / r.height];
    }
    // Every drawn point, front-most design first, with its world and canvas coordinates.
    function drawn() {
      const out = [];
      for (const g of designs) {
        const k = row(g.d, step);
        if (k < 0) continue;
        g.d.points.forEach((key, j) => {
          const w = at(g.d.xyz[k], j);
          out.push({design: g.index, key, world: [w.x, w.y, w.z], screen: screen(w)});
        });
      }
      return out;
    }
    function nearest(px, design) {
      let best = null, bestD = 10;
      for (const p of drawn()) {
        if (design !== undefined && p.design !== design) continue;
        const dist = Math.hypot(p.screen[0] - px[0], p.screen[1] - px[1]);
        if (dist < bestD) best = p, bestD = dist;
      }
      return best;
    }
    // The world point under the pointer, keeping the drag's constraint: along an axis, in a
    // plane, or in the view plane, through the point where the drag started.
    function constrained(px, origin) {
      const ndc = new T.Vector3(px[0] / canvas.width * 2 - 1, 1 - px[1] / canvas.height * 2, 0);
      const o = ndc.clone().unproject(camera), dir = new T.Vector3();
      camera.getWorldDirection(dir);
      if (AXES[constraint]) {
        const u = v3(AXES[constraint]), w = new T.Vector3().subVectors(origin, o);
        const b = u.dot(dir), denom = 1 - b * b;
        if (denom < 1e-6) return null;   // the axis points at the viewer
        const t = (b * w.dot(dir) - w.dot(u)) / denom;
        return origin.clone().addScaledVector(u, t);
      }
      const n = constraint === 'view' ? dir : v3(AXES[PLANE_NORMAL[constraint]]);
      const denom = n.dot(dir);
      if (Math.abs(denom) < 1e-3) return null;   // the plane is seen edge-on
      const t = n.dot(new T.Vector3().subVectors(origin, o)) / denom;
      return o.addScaledVector(dir, t);
    }
    // The picked point's marker and its constraint's line or plane: made once, moved.
    const marker = new T.Points(new T.BufferGeometry().setAttribute('position', new T.Float32BufferAttribute([0, 0, 0], 3)),
      new T.PointsMaterial({color: '#ff00aa', size: 12, sizeAttenuation: false}));
    const axisLine = new T.Line(new T.BufferGeometry().setAttribute('position', new T.Float32BufferAttribute([0, -1, 0, 0, 1, 0], 3)),
      new T.LineBasicMaterial({color: '#ff00aa'}));
    const planeMark = new T.Mesh(new T.PlaneGeometry(1, 1),
      new T.MeshBasicMaterial({color: '#ff00aa', transparent: true, opacity: 0.12, side: T.DoubleSide, depthWrite: false}));
    marks.add(marker, axisLine, planeMark);
    function guide() {
      marks.visible = false;
      if (!selected) return;
      const g = designs[0], k = row(g.d, step), j = g.d.points.indexOf(selected);
      if (k < 0 || j < 0) return;
      const p = at(g.d.xyz[k], j), r = box.getSize(new T.Vector3()).length() / 2;
      marks.visible = true;
      marker.position.copy(p);
      axisLine.visible = !!AXES[constraint];
      planeMark.visible = constraint in PLANE_NORMAL;
      if (axisLine.visible) {
        axisLine.position.copy(p);
        axisLine.quaternion.setFromUnitVectors(Y, v3(AXES[constraint]));
        axisLine.scale.setScalar(r);
        axisLine.material.color.set({x: '#c0392b', y: '#27ae60', z: '#2c6fbb'}[constraint]);
      } else if (planeMark.visible) {
        planeMark.position.copy(p);
        planeMark.quaternion.setFromUnitVectors(new T.Vector3(0, 0, 1), v3(AXES[PLANE_NORMAL[constraint]]));
        planeMark.scale.setScalar(r / 2);
      }
    }
    function label(p) {
      if (opt.describe) return opt.describe(p.key, p.world, p.design);
      const d = sweeps[sweep].designs[p.design];
      return p.key + (sweeps[sweep].designs.length > 1 ? ' (' + d.label + ')' : '') + '\n' +
        p.world.map(v => v.toFixed(1)).join(', ') + ' mm';
    }

    // Picking comes before the orbit controls' own pointerdown (registered first), so a drag
    // that starts on an editable point moves the point instead of the camera.
    canvas.addEventListener('pointerdown', ev => {
      if (!opt.editable || ev.button !== 0) return;
      const p = nearest(pointer(ev), 0);
      if (!p || !opt.canEdit(p.key)) return;
      ev.stopImmediatePropagation();
      selected = p.key;
      drag = {key: p.key, origin: v3(p.world), last: null};
      canvas.setPointerCapture(ev.pointerId);
      guide();
      render();
      if (opt.onSelect) opt.onSelect(p.key, p.world);
    });
    canvas.addEventListener('pointermove', ev => {
      const px = pointer(ev);
      if (drag) {
        const q = constrained(px, drag.origin);
        if (!q) return;
        drag.last = q;
        if (opt.onDrag) opt.onDrag(drag.key, q.clone().sub(drag.origin).toArray(), 'move', ev);
        return;
      }
      const p = nearest(px);
      if (!p) { tip.style.display = 'none'; return; }
      tip.textContent = label(p);
      tip.style.display = 'block';
      tip.style.left = (px[0] * canvas.clientWidth / canvas.width + 12) + 'px';
      tip.style.top = (px[1] * canvas.clientHeight / canvas.height + 12) + 'px';
    });
    const endDrag = () => {
      if (!drag) return;
      const d = drag;
      drag = null;
      if (d.last && opt.onDrag) opt.onDrag(d.key, d.last.clone().sub(d.origin).toArray(), 'end');
    };
    canvas.addEventListener('pointerup', endDrag);
    canvas.addEventListener('pointercancel', endDrag);
    canvas.addEventListener('pointerleave', () => { tip.style.display = 'none'; });

    const controls = new T.OrbitControls(camera, canvas);
    controls.zoomToCursor = true;
    controls.screenSpacePanning = true;
    controls.enableDamping = false;
    controls.mouseButtons = {LEFT: T.MOUSE.ROTATE, MIDDLE: T.MOUSE.DOLLY, RIGHT: T.MOUSE.PAN};
    controls.addEventListener('change', render);

    // The legend: what each colour and line style stands for.
    const legend = root.querySelector('.hp3d-legend');
    function showLegend() {
      if (!legend) return;
      const swatch = (c, text, dashed) => `<span style="white-space:nowrap;margin-right:10px"><span style="display:inline-block;` +
        `width:18px;height:0;border-top:3px ${dashed ? 'dashed' : 'solid'} ${c};vertical-align:middle;margin-right:4px"></span>${text}</span>`;
      // The bodies and elements the designs have, in BODIES' order.
      const used = new Set(), seen = new Set(), kinds = new Set();
      for (const d of sweeps[sweep].designs) {
        const element = new Set((d.elements || []).flatMap(e => [e.from + ':' + e.to, e.to + ':' + e.from]));
        for (const [a, b] of d.segments) if (!element.has(a + ':' + b)) used.add(body(d.points[a], d.points[b])[0]);
        for (const e of d.elements || []) kinds.add(e.kind);
      }
      const parts = BODIES.filter(r => used.has(r[0]) && !seen.has(r[0]) && seen.add(r[0])).map(r => swatch(r[1], r[0]));
      if (kinds.has('spring') || kinds.has('coilover')) parts.push(swatch(ELEMENT_COLOUR.spring, 'spring'));
      if (kinds.has('damper') || kinds.has('coilover')) parts.push(swatch(ELEMENT_COLOUR.damper, 'damper'));
      sweeps[sweep].designs.forEach((d, i) => parts.push(swatch('#333333', escapeHtml(d.label) + (i ? ' (dashed)' : ' (solid)'), i > 0)));
      legend.innerHTML = parts.join(' ');
    }
    function load(keepCamera) {
      // The designs' own geometries and materials go with them (the unit tube is shared).
      world.traverse(o => {
        if (o.geometry && o.geometry !== tube) o.geometry.dispose();
        if (o.material) o.material.dispose();
      });
      world.clear();
      designs = sweeps[sweep].designs.map((d, i) => build(d, i));
      for (const g of designs) world.add(g.group);
      const before = box;
      box = extent();
      groundGrid();
      for (const g of designs) place(g);
      if (!keepCamera || !before) setView('iso');
      showLegend();
      guide();
      render();
    }
    // Regions (the studio's --study): wireframes, purple, a keep-out solid grey, a point
    // outside its hard region red.
    function setRegions(regions) {
      if (regionGroup) {
        scene.remove(regionGroup);
        regionGroup.traverse(o => { if (o.geometry) o.geometry.dispose(); if (o.material) o.material.dispose(); });
      }
      regionGroup = new T.Group();
      for (const r of regions || []) {
        let geometry, place = new T.Object3D();
        if (r.type === 'box') {
          const s = [0, 1, 2].map(i => r.max[i] - r.min[i]);
          geometry = new T.BoxGeometry(s[0], s[1], s[2]);
          place.position.set((r.min[0] + r.max[0]) / 2, (r.min[1] + r.max[1]) / 2, (r.min[2] + r.max[2]) / 2);
        } else if (r.type === 'sphere' || r.type === 'ellipsoid') {
          geometry = new T.SphereGeometry(1, 16, 10);
          place.position.copy(v3(r.centre));
          const s = r.type === 'sphere' ? [r.radius, r.radius, r.radius] : r.semi_axes;
          place.scale.set(s[0], s[1], s[2]);
        } else if (r.type === 'cylinder') {
          geometry = new T.CylinderGeometry(1, 1, 1, 16, 1).translate(0, 0.5, 0);
          span(place, v3(r.ends[0]), v3(r.ends[1]), r.radius);
        } else continue;
        const colour = r.violated ? '#e00000' : r.exclude ? '#888888' : '#7b3fa0';
        const edges = new T.LineSegments(new T.EdgesGeometry(geometry, 25), new T.LineBasicMaterial({color: colour}));
        const fill = new T.Mesh(geometry, new T.MeshBasicMaterial({color: colour, transparent: true, opacity: r.violated ? 0.14 : 0.06, depthWrite: false}));
        edges.position.copy(place.position), edges.quaternion.copy(place.quaternion), edges.scale.copy(place.scale);
        fill.position.copy(place.position), fill.quaternion.copy(place.quaternion), fill.scale.copy(place.scale);
        regionGroup.add(edges, fill);
      }
      scene.add(regionGroup);
      render();
    }

    // The static pages' controls: view buttons, the step slider, play/pause, the sweep selector.
    const slider = root.querySelector('input[type=range]'), value = root.querySelector('.hp3d-value');
    const play = root.querySelector('.hp3d-play'), select = root.querySelector('select.hp3d-sweep');
    function show() {
      for (const g of designs) place(g);
      guide();
      render();
      if (slider) slider.value = step;
      const v = sweeps[sweep].designs[0].input[step];
      if (value) value.textContent = sweeps[sweep].input + ' = ' + (Math.abs(v) < 5e-10 ? 0 : +v.toPrecision(6));
    }
    function reset() {
      const input = sweeps[sweep].designs[0].input;
      if (slider) slider.max = input.length - 1;
      step = input.reduce((best, v, k) => Math.abs(v) < Math.abs(input[best]) ? k : best, 0);
    }
    root.querySelectorAll('button[data-view]').forEach(b => b.addEventListener('click', () => setView(b.dataset.view)));
    if (slider) slider.addEventListener('input', () => { step = +slider.value; show(); });
    if (play) play.addEventListener('click', () => {
      if (timer) { clearInterval(timer); timer = null; play.textContent = 'play'; return; }
      timer = setInterval(() => { step = (step + 1) % sweeps[sweep].designs[0].input.length; show(); }, 150);
      play.textContent = 'pause';
    });
    if (select) select.addEventListener('change', () => { sweep = +select.value; reset(); load(true); show(); });
    window.addEventListener('resize', resize);

    reset();
    renderer.setSize(stage.clientWidth || 900, stage.clientHeight || 560, false);
    box = extent();
    load(false);
    show();

    return {
      steps: () => sweeps[sweep].designs[0].input.length,
      step: () => step,
      // A step outside the sweep is ignored.
      setStep: k => { if (Number.isInteger(k) && k >= 0 && k < sweeps[sweep].designs[0].input.length) { step = k; show(); } },
      setView,
      drawn,
      // Client (page) coordinates of design 0's point `key`, for a pointer event there.
      client: key => {
        const p = drawn().find(q => q.design === 0 && q.key === key);
        if (!p) return null;
        const r = canvas.getBoundingClientRect();
        return [r.left + p.screen[0] * r.width / canvas.width, r.top + p.screen[1] * r.height / canvas.height];
      },
      // The studio: new designs (same sweep layout) with the camera kept; the drag constraint.
      // The studio's new designs, the camera kept, drawn in the next animation frame (after
      // the curves; several updates within one frame are drawn once); then rendered().
      setDesigns: (list, rendered) => {
        sweeps[sweep].designs = list;
        later = rendered || (() => {});
        if (queued) return;
        queued = requestAnimationFrame(() => {
          queued = 0;
          const next = sweeps[sweep].designs;
          const same = next.length === designs.length && next.every((d, i) =>
            d.points.length === designs[i].d.points.length && d.segments.length === designs[i].d.segments.length);
          if (same) designs.forEach((g, i) => { g.d = next[i]; });
          else load(true);
          show();
          later();
        });
      },
      pending: () => queued !== 0,   // a setDesigns not drawn yet
      setConstraint: c => { constraint = c; guide(); render(); },
      select: key => { selected = key; guide(); render(); },
      setRegions,
      canvas,
    };
  }
  window.hardpointView3d = create;
})();
