// The 3D viewer of mrmha (docs/viewer.md): draws the data apps/viewer_html.cpp puts into the page
// (<script id="mrmha-data">) with three.js. Embedded into the tool at build time (cmake/embed_text.cmake).
// It reports what it drew in the pre element viewer-status (the browser test, tests/viewer/, reads it):
//   footsteps=N not_executable=X frames=M solids=S expanded=E ladder=L crawl=C transitions=T fk=ok|... errors=K ready=1
// URL fragment: #frame=N shows frame N paused (the README screenshot); #play starts the animation.
(function () {
  'use strict';
  var data = JSON.parse(document.getElementById('mrmha-data').textContent);
  var plan = data.plan || {frames: [], frame_segment: []};
  var Z = new THREE.Vector3(0, 0, 1);

  // --- page layout: the canvas, a panel with the legend, the toggles and the animation controls ---
  var style = document.createElement('style');
  style.textContent =
      'html,body{margin:0;height:100%;overflow:hidden;font:13px sans-serif;background:#dde4ea}' +
      '#panel{position:absolute;top:8px;left:8px;background:rgba(255,255,255,0.9);padding:8px 10px;' +
      'border-radius:4px;max-width:420px;box-shadow:0 1px 4px rgba(0,0,0,0.3)}' +
      '#panel h1{font-size:14px;margin:0 0 6px 0}#panel label{margin-right:10px;white-space:nowrap}' +
      '.sw{display:inline-block;width:10px;height:10px;margin:0 3px 0 8px;border:1px solid #333}' +
      '#anim{margin-top:6px}#slider{width:100%}#viewer-status,#viewer-errors{display:none}';
  document.head.appendChild(style);
  var panel = document.createElement('div');
  panel.id = 'panel';
  document.body.appendChild(panel);
  function el(tag, parent, text) {
    var e = document.createElement(tag);
    if (text !== undefined) e.textContent = text;
    parent.appendChild(e);
    return e;
  }
  el('h1', panel, data.title);
  var legend = el('div', panel);
  function swatch(colour, text) {
    var s = el('span', legend);
    s.className = 'sw';
    s.style.background = colour;
    el('span', legend, text);
  }
  swatch('#1f77b4', 'left');
  swatch('#2ca02c', 'right');
  swatch('#ff7f0e', 'not executable');
  swatch('#9467bd', 'ladder');
  swatch('#8c564b', 'crawl');
  swatch('#e377c2', 'transition');
  swatch('#d62728', 'expanded');
  var toggles = el('div', panel);
  var status = el('pre', document.body);
  status.id = 'viewer-status';
  var errorsEl = el('pre', document.body);
  errorsEl.id = 'viewer-errors';

  // --- three.js scene, camera, lights, controls ---
  var renderer = new THREE.WebGLRenderer({antialias: true, preserveDrawingBuffer: true});
  renderer.setPixelRatio(window.devicePixelRatio || 1);
  renderer.setSize(window.innerWidth, window.innerHeight);
  document.body.insertBefore(renderer.domElement, panel);
  var scene = new THREE.Scene();
  scene.background = new THREE.Color(0xdde4ea);
  var camera = new THREE.PerspectiveCamera(45, window.innerWidth / window.innerHeight, 0.05, 2000);
  camera.up.copy(Z);
  scene.add(new THREE.AmbientLight(0xffffff, 0.55));
  var sun = new THREE.DirectionalLight(0xffffff, 0.6);
  sun.position.set(0.4, -0.6, 1.0);
  scene.add(sun);

  function quat(q) { return new THREE.Quaternion(q[0], q[1], q[2], q[3]); }
  function vec(p) { return new THREE.Vector3(p[0], p[1], p[2]); }
  function group(name, label, visible) {
    var g = new THREE.Group();
    g.name = name;
    scene.add(g);
    var l = el('label', toggles);
    var box = el('input', l);
    box.type = 'checkbox';
    box.checked = visible;
    box.id = 'toggle-' + name;
    g.visible = visible;
    box.addEventListener('change', function () { g.visible = box.checked; render(); });
    el('span', l, ' ' + label);
    return g;
  }
  // A text label that always faces the camera.
  function label(text, position, colour) {
    var canvas = document.createElement('canvas');
    var ctx = canvas.getContext('2d');
    ctx.font = '28px sans-serif';
    canvas.width = Math.ceil(ctx.measureText(text).width) + 12;
    canvas.height = 36;
    ctx.font = '28px sans-serif';
    ctx.fillStyle = 'rgba(255,255,255,0.8)';
    ctx.fillRect(0, 0, canvas.width, canvas.height);
    ctx.fillStyle = colour;
    ctx.fillText(text, 6, 28);
    var tex = new THREE.CanvasTexture(canvas);
    tex.minFilter = THREE.LinearFilter;
    // The same size on the screen at any distance (about half the canvas's pixels).
    var s = new THREE.Sprite(new THREE.SpriteMaterial({map: tex, depthTest: false, sizeAttenuation: false}));
    s.scale.set(0.0006 * canvas.width, 0.0006 * canvas.height, 1);
    s.position.copy(position);
    s.renderOrder = 10;
    return s;
  }

  // --- the scene's solids ---
  var solids = group('scene', 'scene', true);
  var drawnSolids = 0;
  var cylinderUp = new THREE.Quaternion().setFromUnitVectors(new THREE.Vector3(0, 1, 0), Z);
  data.scene.solids.forEach(function (s) {
    var geometry = s.shape === 'box' ? new THREE.BoxBufferGeometry(s.size[0], s.size[1], s.size[2])
                                     : new THREE.CylinderBufferGeometry(s.size[0], s.size[0], s.size[2], 20);
    var material = new THREE.MeshLambertMaterial({color: s.fill, transparent: s.opacity < 1, opacity: s.opacity});
    var mesh = new THREE.Mesh(geometry, material);
    mesh.name = s.name;
    var holder = new THREE.Group();
    holder.position.copy(vec(s.p));
    holder.quaternion.copy(quat(s.q));
    if (s.shape !== 'box') mesh.quaternion.copy(cylinderUp);  // three's cylinders run along y, ours along z
    holder.add(mesh);
    if (s.role !== 'ground') {
      var edges = new THREE.LineSegments(new THREE.EdgesGeometry(geometry, 30),
                                         new THREE.LineBasicMaterial({color: s.stroke}));
      edges.quaternion.copy(mesh.quaternion);
      holder.add(edges);
    }
    solids.add(holder);
    drawnSolids++;
  });
  var marks = group('goals', 'goals', true);
  data.scene.goals.forEach(function (g) {
    var ring = new THREE.Mesh(new THREE.RingBufferGeometry(0.18, 0.25, 32),
                              new THREE.MeshBasicMaterial({color: 0x17becf, side: THREE.DoubleSide}));
    ring.position.set(g.p[0], g.p[1], g.p[2] + 0.01);
    marks.add(ring);
    marks.add(label('goal ' + g.name, new THREE.Vector3(g.p[0], g.p[1], g.p[2] + 0.4), '#0b7285'));
  });
  if (data.scene.start) {
    var st = data.scene.start;
    var pts = [[st.min[0], st.min[1]], [st.max[0], st.min[1]], [st.max[0], st.max[1]], [st.min[0], st.max[1]]];
    var g = new THREE.BufferGeometry().setFromPoints(pts.map(function (p) {
      return new THREE.Vector3(p[0], p[1], st.z + 0.01);
    }));
    marks.add(new THREE.LineLoop(g, new THREE.LineBasicMaterial({color: 0x17becf})));
  }

  // --- the plan: footsteps, ladder contacts, crawl poses, transitions, the line through the states ---
  var steps = group('footsteps', 'plan', true);
  var drawnFootsteps = 0, drawnNotExecutable = 0, drawnLadder = 0, drawnCrawl = 0, drawnTransitions = 0;
  var sole = plan.sole || [[0.13, 0.065], [-0.09, 0.065], [-0.09, -0.065], [0.13, -0.065]];
  var soleShape = new THREE.Shape(sole.map(function (p) { return new THREE.Vector2(p[0], p[1]); }));
  var soleGeometry = new THREE.ShapeBufferGeometry(soleShape);
  var soleOutline = new THREE.BufferGeometry().setFromPoints(sole.map(function (p) {
    return new THREE.Vector3(p[0], p[1], 0);
  }));
  (plan.footsteps || []).forEach(function (f) {
    var holder = new THREE.Group();
    holder.position.set(f.p[0], f.p[1], f.p[2] + 0.006);
    holder.quaternion.setFromAxisAngle(Z, f.yaw);
    holder.add(new THREE.Mesh(soleGeometry, new THREE.MeshBasicMaterial(
        {color: f.colour, transparent: true, opacity: 0.45, side: THREE.DoubleSide})));
    holder.add(new THREE.LineLoop(soleOutline, new THREE.LineBasicMaterial({color: f.colour})));
    holder.userData = f;
    steps.add(holder);
    drawnFootsteps++;
    if (!f.executable) drawnNotExecutable++;
  });
  var armGeometry = new THREE.SphereBufferGeometry(0.03, 12, 8);
  var legGeometry = new THREE.SphereBufferGeometry(0.045, 12, 8);
  (plan.ladder || []).forEach(function (c) {
    var m = new THREE.Mesh(c.arm ? armGeometry : legGeometry,
                           new THREE.MeshLambertMaterial({color: '#9467bd', transparent: c.arm, opacity: 0.6}));
    m.position.copy(vec(c.p));
    steps.add(m);
    drawnLadder++;
  });
  if (plan.crawl_body) {
    var b = plan.crawl_body;
    var size = [b.max[0] - b.min[0], b.max[1] - b.min[1], b.max[2] - b.min[2]];
    var centre = new THREE.Vector3((b.max[0] + b.min[0]) / 2, (b.max[1] + b.min[1]) / 2, (b.max[2] + b.min[2]) / 2);
    var crawlEdges = new THREE.EdgesGeometry(new THREE.BoxBufferGeometry(size[0], size[1], size[2]));
    (plan.crawl || []).forEach(function (c) {
      var holder = new THREE.Group();
      holder.position.copy(vec(c.p));
      holder.quaternion.setFromAxisAngle(Z, c.yaw);
      var box = new THREE.LineSegments(crawlEdges, new THREE.LineBasicMaterial({color: '#8c564b'}));
      box.position.copy(centre);
      holder.add(box);
      steps.add(holder);
      drawnCrawl++;
    });
  }
  (plan.transitions || []).forEach(function (t) {
    var m = new THREE.Mesh(new THREE.SphereBufferGeometry(0.07, 16, 12), new THREE.MeshBasicMaterial({color: '#e377c2'}));
    m.position.copy(vec(t.p));
    steps.add(m);
    steps.add(label(t.label, new THREE.Vector3(t.p[0], t.p[1], t.p[2] + 0.35), '#a0307a'));
    drawnTransitions++;
  });
  if (plan.path && plan.path.length > 1) {
    steps.add(new THREE.Line(new THREE.BufferGeometry().setFromPoints(plan.path.map(function (p) {
      return new THREE.Vector3(p[0], p[1], p[2] + 0.02);
    })), new THREE.LineBasicMaterial({color: '#7f7f7f'})));
  }

  // --- the expanded states: a point cloud ---
  var cloud = group('expanded', 'expanded states (' + data.expanded.length / 3 + ' of ' + data.expanded_total + ')',
                    true);
  if (data.expanded.length > 0) {
    var pg = new THREE.BufferGeometry();
    pg.setAttribute('position', new THREE.Float32BufferAttribute(data.expanded, 3));
    cloud.add(new THREE.Points(pg, new THREE.PointsMaterial({color: '#d62728', size: 3, sizeAttenuation: false})));
  }

  // --- the robot: its links as a tree of Object3D, the page's own forward kinematics ---
  var robot = group('robot', 'robot', true);
  var links = [];
  var robotMaterial = new THREE.MeshLambertMaterial({color: 0x9aa4ad});
  if (data.robot) {
    data.robot.links.forEach(function (l, i) {
      var o = new THREE.Group();
      o.name = l.name;
      o.userData = l;
      if (l.parent < 0) robot.add(o); else links[l.parent].add(o);
      if (l.p) {
        o.userData.origin = vec(l.p);
        o.userData.rotation = quat(l.q);
        o.userData.axisV = vec(l.axis);
      }
      l.shapes.forEach(function (s) {
        var geometry;
        if (s.type === 'mesh') {
          geometry = new THREE.BufferGeometry();
          geometry.setAttribute('position', new THREE.Float32BufferAttribute(s.vertices, 3));
          geometry.setIndex(s.triangles);
          geometry.computeVertexNormals();
          o.add(new THREE.Mesh(geometry, robotMaterial));
          return;
        }
        if (s.type === 'box') geometry = new THREE.BoxBufferGeometry(s.size[0], s.size[1], s.size[2]);
        else if (s.type === 'sphere') geometry = new THREE.SphereBufferGeometry(s.radius, 12, 8);
        else geometry = new THREE.CylinderBufferGeometry(s.radius, s.radius, s.length, 16);
        var m = new THREE.Mesh(geometry, robotMaterial);
        var h = new THREE.Group();
        h.position.copy(vec(s.p));
        h.quaternion.copy(quat(s.q));
        if (s.type === 'cylinder') m.quaternion.copy(cylinderUp);
        h.add(m);
        o.add(h);
      });
      links.push(o);
    });
  }
  var frames = plan.frames || [];
  robot.visible = frames.length > 0;
  var jointRotation = new THREE.Quaternion();
  function showFrame(k) {
    if (!data.robot || frames.length === 0) return;
    var f = frames[k];
    links.forEach(function (o) {
      var l = o.userData;
      if (l.parent < 0) {
        o.position.set(f[1], f[2], f[3]);
        o.quaternion.set(f[4], f[5], f[6], f[7]);
        return;
      }
      var q = l.dof >= 0 ? f[8 + l.dof] : 0;
      o.position.copy(l.origin);
      o.quaternion.copy(l.rotation);
      if (l.type === 'revolute') {
        jointRotation.setFromAxisAngle(l.axisV, q);
        o.quaternion.multiply(jointRotation);
      } else if (l.type === 'prismatic') {
        o.position.add(l.axisV.clone().multiplyScalar(q).applyQuaternion(l.rotation));
      }
    });
    robot.updateMatrixWorld(true);
  }
  // The page's kinematics against the tool's (frame 0, one link): a mismatch is an error.
  var fk = 'none';
  if (data.fk && frames.length > 0) {
    showFrame(0);
    var w = new THREE.Vector3().setFromMatrixPosition(links[data.fk.link].matrixWorld);
    var d = w.distanceTo(vec(data.fk.p));
    fk = d < 2e-3 ? 'ok' : 'mismatch ' + d.toFixed(4);
    if (fk !== 'ok') window.mrmhaErrors.push('forward kinematics differ from the tool\'s by ' + d.toFixed(4) + ' m');
  }

  // --- camera: the whole scene from the south-west, above ---
  var bounds = data.scene.bounds;
  var lo = bounds ? vec(bounds[0]) : new THREE.Vector3(-1, -1, 0);
  var hi = bounds ? vec(bounds[1]) : new THREE.Vector3(1, 1, 1);
  lo.z = Math.max(lo.z, -0.1);
  var mid = lo.clone().add(hi).multiplyScalar(0.5);
  var extent = hi.clone().sub(lo).length();
  camera.position.set(mid.x - 0.3 * extent, mid.y - 0.6 * extent, mid.z + 0.5 * extent);
  camera.far = 20 * extent + 100;
  camera.updateProjectionMatrix();
  var controls = new THREE.OrbitControls(camera, renderer.domElement);
  controls.target.copy(mid);
  controls.update();

  // --- the animation: play/pause, time slider, the current segment ---
  var anim = el('div', panel);
  anim.id = 'anim';
  var frame = 0, playing = false, clock = 0;
  var button, slider, info;
  var times = frames.map(function (f) { return f[0]; });
  var duration = times.length > 0 ? times[times.length - 1] : 0;
  function segmentText(k) {
    var s = plan.frame_segment ? plan.frame_segment[k] : -1;
    if (s === undefined || s < 0 || !plan.segments || !plan.segments[s]) return '';
    var seg = plan.segments[s];
    return 'segment ' + s + ': ' + seg.rep + ' on ' + seg.element + (seg.executable ? '' : ' (tracked)');
  }
  function setFrame(k) {
    frame = Math.max(0, Math.min(frames.length - 1, k));
    showFrame(frame);
    if (slider) slider.value = String(frame);
    var seg = segmentText(frame);
    if (info) info.textContent = 't ' + times[frame].toFixed(2) + ' / ' + duration.toFixed(2) + ' s, frame ' +
                                 (frame + 1) + ' of ' + frames.length + (seg ? '; ' + seg : '');
  }
  if (frames.length > 0) {
    button = el('button', anim, 'play');
    button.id = 'play';
    button.addEventListener('click', function () {
      playing = !playing;
      button.textContent = playing ? 'pause' : 'play';
      clock = times[frame];
      if (playing) window.requestAnimationFrame(tick);
    });
    slider = el('input', anim);
    slider.type = 'range';
    slider.id = 'slider';
    slider.min = '0';
    slider.max = String(frames.length - 1);
    slider.addEventListener('input', function () { setFrame(parseInt(slider.value, 10)); clock = times[frame]; render(); });
    info = el('div', anim);
    info.id = 'segment';
  } else {
    el('div', anim, data.robot ? 'no full-body motion in this plan' : '');
  }
  var hash = window.location.hash || '';
  var m = /frame=(\d+)/.exec(hash);
  if (frames.length > 0) setFrame(m ? parseInt(m[1], 10) : 0);
  if (hash.indexOf('play') >= 0 && frames.length > 0) button.click();

  function render() { renderer.render(scene, camera); }
  // Frames are drawn only while playing (a paused page draws on a change: no busy loop).
  var last = null;
  function tick(now) {
    if (!playing) {
      last = null;
      return;
    }
    if (last !== null) clock += (now - last) / 1000;
    if (clock > duration) clock = 0;
    var k = frame;
    if (times[k] > clock) k = 0;
    while (k + 1 < times.length && times[k + 1] <= clock) k++;
    setFrame(k);
    last = now;
    render();
    window.requestAnimationFrame(tick);
  }
  controls.addEventListener('change', render);
  window.addEventListener('resize', function () {
    camera.aspect = window.innerWidth / window.innerHeight;
    camera.updateProjectionMatrix();
    renderer.setSize(window.innerWidth, window.innerHeight);
    render();
  });
  render();

  function report() {
    status.textContent = 'footsteps=' + drawnFootsteps + ' not_executable=' + drawnNotExecutable +
                         ' frames=' + frames.length + ' solids=' + drawnSolids +
                         ' expanded=' + data.expanded.length / 3 + ' ladder=' + drawnLadder + ' crawl=' + drawnCrawl +
                         ' transitions=' + drawnTransitions + ' fk=' + fk.replace(' ', ':') + ' errors=' +
                         window.mrmhaErrors.length + ' ready=1';
    errorsEl.textContent = window.mrmhaErrors.join('\n');
  }
  report();
  window.addEventListener('error', report);
})();
