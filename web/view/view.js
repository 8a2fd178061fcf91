/* The 3-D view of airplane: the airframe, a flight and the modes, drawn with three.js r111.
 * The data (script#view-data) come from the program; this file only draws them.
 * Axes: the data are in body axes (x forward, y right, z down) and earth axes
 * (north-east-down); a group turned +90 deg about x maps NED onto three.js's y-up world.
 * URL parameters (for links and the tests): tab=airframe|flight|modes, t=SECONDS (flight),
 * set=N, mode=NAME, tau=FRACTION (modes: a still at that fraction of the loop), play=0|1. */
(function () {
  'use strict';

  // Any error the page meets is kept on <body> for the tests (data-error).
  window.addEventListener('error', function (e) { document.body.dataset.error = e.message; });
  var data = JSON.parse(document.getElementById('view-data').textContent);
  var params = new URLSearchParams(window.location.search);
  var FT = 0.3048, DEG = Math.PI / 180;
  var ROLE_COLOURS = { wing: 0xe8891c, htail: 0x2f7fc1, fin: 0x3aa655, other: 0x8d96a3 };
  var $ = function (id) { return document.getElementById(id); };

  function fail(message) {
    var box = $('error');
    box.textContent = message;
    box.hidden = false;
    document.body.dataset.ready = 'error';
  }

  function webglAvailable() {
    try {
      var c = document.createElement('canvas');
      return !!(window.WebGLRenderingContext && (c.getContext('webgl') || c.getContext('experimental-webgl')));
    } catch (e) {
      return false;
    }
  }

  if (typeof THREE === 'undefined' || !THREE.OrbitControls) {
    fail('three.js did not load, so nothing can be drawn.');
    return;
  }
  if (!webglAvailable()) {
    fail('This page draws with WebGL, which this browser does not offer or has switched off ' +
         '(check its hardware-acceleration setting). The data are in the page itself, as JSON ' +
         'in the element script#view-data.');
    return;
  }

  // ---- Renderer, camera, lights -------------------------------------------------------------
  var stage = $('stage');
  var renderer = new THREE.WebGLRenderer({ antialias: true, preserveDrawingBuffer: true });
  renderer.setPixelRatio(window.devicePixelRatio || 1);
  stage.appendChild(renderer.domElement);
  var camera = new THREE.PerspectiveCamera(35, 1, 0.05, 1e6);
  var controls = new THREE.OrbitControls(camera, renderer.domElement);
  controls.enableDamping = false;
  controls.screenSpacePanning = true;

  function newScene(background) {
    var s = new THREE.Scene();
    s.background = new THREE.Color(background);
    s.add(new THREE.HemisphereLight(0xffffff, 0x8090a0, 0.85));
    var sun = new THREE.DirectionalLight(0xffffff, 0.55);
    sun.position.set(-1, 3, -2);
    s.add(sun);
    var ned = new THREE.Group();
    ned.rotation.x = Math.PI / 2;  // (n, e, d) -> (n, -d, e): north x, up y, east z
    s.add(ned);
    return { scene: s, ned: ned };
  }

  function v3(a) { return new THREE.Vector3(a[0], a[1], a[2]); }

  // A round number near x: 1, 2 or 5 times a power of ten.
  function nice(x) {
    var p = Math.pow(10, Math.floor(Math.log10(x)));
    var m = x / p;
    return p * (m < 1.5 ? 1 : m < 3.5 ? 2 : m < 7.5 ? 5 : 10);
  }

  // A text label that always faces the camera; `height` in world units.
  function label(text, height, colour) {
    var canvas = document.createElement('canvas');
    var ctx = canvas.getContext('2d');
    var px = 48;
    ctx.font = px + 'px sans-serif';
    canvas.width = Math.ceil(ctx.measureText(text).width) + 16;
    canvas.height = px + 16;
    ctx.font = px + 'px sans-serif';
    ctx.fillStyle = colour || '#1d2733';
    ctx.textBaseline = 'middle';
    ctx.fillText(text, 8, canvas.height / 2);
    var tex = new THREE.CanvasTexture(canvas);
    tex.minFilter = THREE.LinearFilter;
    var sprite = new THREE.Sprite(new THREE.SpriteMaterial({ map: tex, depthTest: false }));
    sprite.scale.set(height * canvas.width / canvas.height, height, 1);
    sprite.renderOrder = 10;
    return sprite;
  }

  function line(points, colour, opacity) {
    var g = new THREE.BufferGeometry().setFromPoints(points);
    var m = new THREE.LineBasicMaterial({ color: colour, transparent: opacity < 1, opacity: opacity });
    return new THREE.Line(g, m);
  }

  // ---- The airframe in body axes ------------------------------------------------------------
  // opts: masses (spheres), axes (body axes), ghost (a faint copy).
  function airplane(af, opts) {
    var group = new THREE.Group();
    var byRole = {};
    af.panels.forEach(function (p) { (byRole[p.role] = byRole[p.role] || []).push(p); });
    Object.keys(byRole).forEach(function (role) {
      var pos = [];
      byRole[role].forEach(function (p) {
        var c = p.corners_m;
        [0, 1, 2, 0, 2, 3].forEach(function (i) { pos.push(c[i][0], c[i][1], c[i][2]); });
      });
      var g = new THREE.BufferGeometry();
      g.setAttribute('position', new THREE.Float32BufferAttribute(pos, 3));
      g.computeVertexNormals();
      var m = opts.ghost
        ? new THREE.MeshBasicMaterial({ color: 0x9aa5b1, transparent: true, opacity: 0.25,
          side: THREE.DoubleSide, depthWrite: false })
        : new THREE.MeshLambertMaterial({ color: ROLE_COLOURS[role] || ROLE_COLOURS.other,
          side: THREE.DoubleSide, polygonOffset: true, polygonOffsetFactor: 1 });
      group.add(new THREE.Mesh(g, m));
      if (!opts.ghost)
        group.add(new THREE.LineSegments(new THREE.EdgesGeometry(g),
          new THREE.LineBasicMaterial({ color: 0x3b2a14 })));
    });
    // The control surfaces' flaps, coloured over their panels.
    if (!opts.ghost && af.flaps && af.flaps.length) {
      var fpos = [];
      af.flaps.forEach(function (f) {
        var c = f.corners_m;
        [0, 1, 2, 0, 2, 3].forEach(function (i) { fpos.push(c[i][0], c[i][1], c[i][2]); });
      });
      var fg = new THREE.BufferGeometry();
      fg.setAttribute('position', new THREE.Float32BufferAttribute(fpos, 3));
      fg.computeVertexNormals();
      group.add(new THREE.Mesh(fg, new THREE.MeshLambertMaterial({ color: 0xe67e22,
        side: THREE.DoubleSide, polygonOffset: true, polygonOffsetFactor: -1 })));
    }
    var span = af.span_m;
    // The thrust lines: an arrow from the point each acts at, along it.
    if (!opts.ghost && af.thrusts && af.thrusts.length) {
      af.thrusts.forEach(function (t) {
        group.add(new THREE.ArrowHelper(v3(t.direction).normalize(), v3(t.r_m), 0.2 * span,
          0x6a1b9a, 0.05 * span, 0.025 * span));
      });
    }
    if (opts.masses) {
      var mmax = Math.max.apply(null, af.masses.map(function (m) { return m.mass_kg; }));
      var ball = new THREE.SphereBufferGeometry(1, 20, 14);
      var mat = new THREE.MeshLambertMaterial({ color: 0x5d6b7c });
      af.masses.forEach(function (m) {
        var s = new THREE.Mesh(ball, mat);
        s.scale.setScalar(0.035 * span * Math.cbrt(m.mass_kg / mmax));
        s.position.copy(v3(m.r_m));
        group.add(s);
      });
      var cg = new THREE.Mesh(ball, new THREE.MeshBasicMaterial({ color: 0x000000 }));
      cg.scale.setScalar(0.02 * span);
      group.add(cg);
      var cgLabel = label('CG', 0.04 * span);
      cgLabel.position.set(0, 0, -0.06 * span);
      group.add(cgLabel);
    }
    if (opts.axes) {
      [['x', 0xd62728, [1, 0, 0]], ['y', 0x2ca02c, [0, 1, 0]], ['z', 0x1f77b4, [0, 0, 1]]]
        .forEach(function (a) {
          var dir = v3(a[2]);
          var len = 0.3 * span;
          group.add(new THREE.ArrowHelper(dir, new THREE.Vector3(), len, a[1], 0.06 * span, 0.03 * span));
          var l = label(a[0], 0.05 * span, '#' + a[1].toString(16).padStart(6, '0'));
          l.position.copy(dir.multiplyScalar(len * 1.12));
          group.add(l);
        });
    }
    return group;
  }

  function frame(box, dir, fill) {
    // Puts the camera on `dir` from the box's centre, far enough to see all of it.
    var centre = box.getCenter(new THREE.Vector3());
    var radius = box.getSize(new THREE.Vector3()).length() / 2;
    var dist = radius / Math.sin(camera.fov * DEG / 2) * (fill || 1);
    camera.position.copy(centre).add(dir.clone().normalize().multiplyScalar(dist));
    camera.near = dist / 1000;
    camera.far = dist * 20;
    camera.updateProjectionMatrix();
    controls.target.copy(centre);
    controls.update();
  }

  // ---- Views: each has a scene, shows itself (camera), and draws a time -------------------
  var views = {};
  var af0 = data.airframes[0];

  views.airframe = (function () {
    var w = newScene(0xf4f6f9);
    var plane = airplane(af0, { masses: true, axes: true });
    w.ned.add(plane);
    var legend = $('airframe-legend');
    var roles = {};
    af0.panels.forEach(function (p) { roles[p.role] = (roles[p.role] || 0) + p.area_m2; });
    Object.keys(roles).forEach(function (r) {
      var li = document.createElement('li');
      li.innerHTML = '<span class="swatch" style="background:#' +
        (ROLE_COLOURS[r] || ROLE_COLOURS.other).toString(16).padStart(6, '0') + '"></span>';
      li.appendChild(document.createTextNode(r + ': ' + (roles[r] / (FT * FT)).toFixed(1) + ' ft²'));
      legend.appendChild(li);
    });
    var mass = document.createElement('li');
    mass.textContent = af0.masses.length + ' point masses, ' + af0.mass_kg.toFixed(1) + ' kg (' +
      (af0.mass_kg / 0.45359237).toFixed(0) + ' lb); ' + af0.panels.length + ' panels';
    legend.appendChild(mass);
    (af0.thrusts || []).forEach(function (t) {
      var li = document.createElement('li');
      li.innerHTML = '<span class="swatch" style="background:#6a1b9a"></span>';
      li.appendChild(document.createTextNode('thrust line ' + t.name + ': ' +
        (t.static_thrust_n / 4.4482216152605).toFixed(0) + ' lbf static'));
      legend.appendChild(li);
    });
    $('airframe-name').textContent = af0.name;
    return {
      scene: w.scene,
      show: function () {
        w.scene.updateMatrixWorld();
        frame(new THREE.Box3().setFromObject(plane), new THREE.Vector3(0.9, 0.75, -1.2), 0.62);
      },
      duration: function () { return 0; },
      draw: function () {}
    };
  })();

  views.flight = (function () {
    var f = data.flights[0];
    if (!f) return null;
    var w = newScene(0xe9eff5);
    var col = f.columns;
    var n = col.t_s.length;
    var n0 = col.x_ft[0] * FT, e0 = col.y_ft[0] * FT;
    var altMin = Math.min.apply(null, col.altitude_ft), altMax = Math.max.apply(null, col.altitude_ft);
    var pts = [], quats = [];
    var i;
    // Round steps (ft): about twelve grid squares along the path, five altitude ticks.
    var ext = 10 * af0.span_m;
    for (i = 0; i < n; ++i) {
      ext = Math.max(ext, Math.abs(col.x_ft[i] * FT - n0), Math.abs(col.y_ft[i] * FT - e0));
    }
    var step = nice(ext / FT / 12);
    var altStep = nice(Math.max(altMax - altMin, 1) / 4);
    // The grid lies a round altitude below the lowest point, or on the ground when that is
    // nearer than the height the flight spans.
    var altRef = Math.floor(altMin / altStep) * altStep - altStep;
    if (altRef < altMax - altMin) altRef = 0;
    // Heights drawn exaggerated (a round factor) when the flight spans little height for its
    // length, so that the climb or descent can be seen; the airplane's attitude is not.
    var vex = Math.min(nice(Math.max(1, 0.2 * ext / ((altMax - altRef) * FT))), 100);
    if (vex < 2) vex = 1;
    for (i = 0; i < n; ++i) {
      pts.push(new THREE.Vector3(col.x_ft[i] * FT - n0, col.y_ft[i] * FT - e0,
        -(col.altitude_ft[i] - altRef) * FT * vex));
      quats.push(new THREE.Quaternion().setFromEuler(new THREE.Euler(
        col.phi_deg[i] * DEG, col.theta_deg[i] * DEG, col.psi_deg[i] * DEG, 'ZYX')));
    }
    var box = new THREE.Box3().setFromPoints(pts);
    // The whole path as a line, the part flown by the slider's time as a tube over it: one
    // tube segment per sample interval, so that a draw range shows the flown part.
    var curve = new THREE.Curve();
    curve.getPoint = function (u, target) {
      var x = Math.min(Math.max(u, 0), 1) * (n - 1), k = Math.min(Math.floor(x), n - 2);
      return (target || new THREE.Vector3()).lerpVectors(pts[k], pts[k + 1], x - k);
    };
    curve.getPointAt = curve.getPoint;
    curve.getTangentAt = curve.getTangent;
    w.ned.add(line(pts, 0x8fa3b8, 1));
    var flown = new THREE.Mesh(new THREE.TubeBufferGeometry(curve, n - 1, 0.02 * step * FT, 6, false),
      new THREE.MeshLambertMaterial({ color: 0x16365c }));
    w.ned.add(flown);
    // The path's shadow on the grid, and drop lines every tenth of the flight.
    w.ned.add(line(pts.map(function (p) { return new THREE.Vector3(p.x, p.y, 0); }), 0xaab6c4, 1));
    for (i = 0; i < n; i += Math.max(1, Math.floor(n / 10))) {
      w.ned.add(line([pts[i], new THREE.Vector3(pts[i].x, pts[i].y, 0)], 0xaab6c4, 1));
    }
    // The grid, square, one step beyond the path on every side.
    var g = step * FT;
    var side = Math.ceil(Math.max(box.max.x - box.min.x, box.max.y - box.min.y) / g) + 2;
    var cx = (box.min.x + box.max.x) / 2, cy = (box.min.y + box.max.y) / 2;
    cx = Math.round(cx / g) * g;
    cy = Math.round(cy / g) * g;
    var grid = new THREE.GridHelper(side * g, side, 0x8a99aa, 0xc9d2dc);
    grid.position.set(cx, 0, cy);  // world (north, up, east)
    w.scene.add(grid);
    var north = label('N →', g * 0.4, '#5b6776');
    north.position.set(cx + (side / 2 - 0.5) * g, box.max.y + g, 0);
    w.ned.add(north);
    // The altitude scale: a pole at the start, west of the path, ticked every altStep.
    var pole = new THREE.Vector3(0, box.min.y - g, 0);
    var top = Math.ceil(altMax / altStep) * altStep;
    var textH = Math.min(altStep * FT * vex * 0.5, g * 0.25);
    w.ned.add(line([pole, pole.clone().setZ(-(top - altRef) * FT * vex)], 0x1d2733, 1));
    for (var a = altRef; a <= top + 1e-9; a += altStep) {
      var mark = pole.clone().setZ(-(a - altRef) * FT * vex);
      w.ned.add(line([mark, mark.clone().setY(mark.y - g * 0.15)], 0x1d2733, 1));
      var l = label(a.toFixed(0) + ' ft', textH);
      l.position.copy(mark).setY(mark.y - g * 0.2 - l.scale.x / 2);
      w.ned.add(l);
    }
    // The airplane, drawn larger than life so that it can be seen against the path.
    var scale = Math.max(1, Math.round(ext / 12 / af0.span_m));
    var plane = airplane(af0, {});
    plane.scale.setScalar(scale);
    w.ned.add(plane);
    $('flight-name').textContent = f.label + (f.source !== 'computed' ? ' (' + f.source + ')' : '');
    $('flight-scale').textContent = 'Airplane drawn ' + scale + '× life size. Grid: ' + step +
      ' ft squares at ' + altRef + ' ft' + (altRef === 0 ? ' (the ground)' : '') +
      ', with the path\'s shadow and drop lines; heights drawn ' +
      (vex > 1 ? vex + '× exaggerated' : 'to scale') + '. The path is dark up to the time shown.';
    var follow = $('follow');
    var last = new THREE.Vector3();

    function at(t) {
      // The sample interval holding t, and where in it.
      var lo = 0, hi = n - 1;
      if (t <= col.t_s[0]) return [0, 0, 0];
      if (t >= col.t_s[n - 1]) return [n - 1, n - 1, 0];
      while (hi - lo > 1) {
        var mid = (lo + hi) >> 1;
        if (col.t_s[mid] <= t) lo = mid; else hi = mid;
      }
      return [lo, hi, (t - col.t_s[lo]) / (col.t_s[hi] - col.t_s[lo])];
    }
    function value(name, k) {
      var c = col[name];
      return c[k[0]] + (c[k[1]] - c[k[0]]) * k[2];
    }
    var rows = [
      ['p', 'p_rad_s', 'rad/s', 5], ['q', 'q_rad_s', 'rad/s', 5], ['r', 'r_rad_s', 'rad/s', 5],
      ['φ', 'phi_deg', '°', 2], ['θ', 'theta_deg', '°', 2], ['ψ', 'psi_deg', '°', 2],
      ['α', 'alpha_deg', '°', 3], ['β', 'beta_deg', '°', 3], ['TAS', 'tas_kt', 'kt', 2],
      ['altitude', 'altitude_ft', 'ft', 1]];
    var readout = $('readout');
    var cells = rows.map(function (r) {
      var tr = readout.insertRow();
      tr.insertCell().outerHTML = '<th>' + r[0] + '</th>';
      var td = tr.insertCell();
      var unit = tr.insertCell();
      unit.className = 'unit';
      unit.textContent = r[2];
      return td;
    });
    return {
      scene: w.scene,
      show: function () {
        w.scene.updateMatrixWorld();
        var b = new THREE.Box3().setFromPoints(pts.concat(pts.map(function (p) {
          return new THREE.Vector3(p.x, p.y, 0);
        }))).applyMatrix4(w.ned.matrixWorld);
        frame(b, new THREE.Vector3(-0.45, 0.75, 1), 0.85);
        last.copy(plane.position);
      },
      duration: function () { return col.t_s[n - 1]; },
      start: function () { return col.t_s[0]; },
      draw: function (t) {
        var k = at(t);
        plane.position.lerpVectors(pts[k[0]], pts[k[1]], k[2]);
        THREE.Quaternion.slerp(quats[k[0]], quats[k[1]], plane.quaternion, k[2]);
        flown.geometry.setDrawRange(0, k[1] * 6 * 6);
        if (follow.checked) {
          var d = plane.position.clone().sub(last).applyQuaternion(w.ned.quaternion);
          camera.position.add(d);
          controls.target.add(d);
          controls.update();
        }
        last.copy(plane.position);
        rows.forEach(function (r, j) {
          var v = value(r[1], k);
          // (0 rather than -0.000 for a value that rounds to zero.)
          cells[j].textContent = (v === null || isNaN(v)) ? '–' : (Number(v.toFixed(r[3])) || 0).toFixed(r[3]);
        });
        $('time-label').textContent = 't = ' + t.toFixed(2) + ' s of ' + col.t_s[n - 1].toFixed(1) + ' s';
      }
    };
  })();

  views.modes = (function () {
    if (!data.mode_sets.length) return null;
    var w = newScene(0xf4f6f9);
    var setSelect = $('mode-set');
    data.mode_sets.forEach(function (s, k) { setSelect.add(new Option(s.label, k)); });
    var set = null, mode = null, plane = null, ghost = null, loop = 1, amp = 1, grow = false, shrink = 1;

    function eigen(m) {
      var re = m.real_per_s, im = m.imag_rad_s;
      return re.toPrecision(4) + (im ? ' ± ' + Math.abs(im).toPrecision(4) + 'i' : '') + ' 1/s';
    }
    function fmt(v, digits, unit) { return v === null ? '–' : v.toFixed(digits) + ' ' + unit; }

    function pick(k, name) {
      set = data.mode_sets[k];
      setSelect.value = k;
      if (plane) w.ned.remove(plane, ghost);
      var af = data.airframes[set.airframe];
      var q0 = new THREE.Quaternion(set.trim.q_nb[1], set.trim.q_nb[2], set.trim.q_nb[3], set.trim.q_nb[0]);
      plane = airplane(af, {});
      ghost = airplane(af, { ghost: true });
      ghost.quaternion.copy(q0);
      plane.userData.q0 = q0;
      w.ned.add(ghost, plane);
      var list = $('mode-list');
      list.textContent = '';
      set.modes.forEach(function (m) {
        var b = document.createElement('button');
        b.type = 'button';
        b.textContent = m.name.replace(/_/g, ' ');
        b.dataset.mode = m.name;
        b.onclick = function () { choose(m.name); };
        list.appendChild(b);
      });
      choose(name && set.modes.some(function (m) { return m.name === name; }) ? name : set.modes[0].name);
    }

    function choose(name) {
      mode = set.modes.filter(function (m) { return m.name === name; })[0];
      Array.prototype.forEach.call($('mode-list').children, function (b) {
        b.classList.toggle('active', b.dataset.mode === name);
      });
      // One loop: two periods of an oscillation, two times to half (double) of a real mode.
      var s = mode.real_per_s;
      loop = mode.oscillatory ? 2 * mode.period_s : 2 * Math.LN2 / Math.max(Math.abs(s), 1e-6);
      grow = s > 0;
      // The attitude angle reaches at most the chosen amplitude over the loop.
      var rot = mode.rotation_n_rad.reduce(function (acc, c) { return acc + c[0] * c[0] + c[1] * c[1]; }, 0);
      amp = Number($('mode-amplitude').value) * DEG / Math.sqrt(rot) * (grow ? Math.exp(-s * loop) : 1);
      // Displacements larger than the span are drawn shrunk, so that the airplane stays in view.
      var peak = amp * (grow ? Math.exp(s * loop) : 1) * Math.sqrt(mode.offset_n_m.reduce(function (acc, c) {
        return acc + c[0] * c[0] + c[1] * c[1];
      }, 0));
      var span = data.airframes[set.airframe].span_m;
      shrink = peak > span ? span / peak : 1;
      var info = $('mode-info');
      info.textContent = '';
      [['mode', mode.name.replace(/_/g, ' '), ''], ['eigenvalue', eigen(mode), ''],
        ['period', fmt(mode.period_s, 2, 's'), ''], ['damping ratio', fmt(mode.damping_ratio, 3, ''), ''],
        ['ωn', fmt(mode.natural_frequency_rad_s, 3, 'rad/s'), ''],
        [mode.stable ? 'time to half' : 'time to double',
          fmt(mode.stable ? mode.time_to_half_s : mode.time_to_double_s, 2, 's'), '']
      ].forEach(function (r) {
        var tr = info.insertRow();
        tr.insertCell().outerHTML = '<th>' + r[0] + '</th>';
        tr.insertCell().textContent = r[1];
      });
      $('mode-note').textContent = 'About the trimmed glide at ' + set.trim.cas_kt.toFixed(1) +
        ' kt CAS, α ' + set.trim.alpha_deg.toFixed(2) + '°. Faint: the trimmed airplane moving ' +
        'steadily; solid: the airplane in the mode, its attitude to scale, its displacement ' +
        'from the trim point ' + (shrink < 1 ? 'drawn at 1:' + (1 / shrink).toPrecision(2) +
        ' (up to ' + (peak / FT).toPrecision(3) + ' ft)' : 'to scale') +
        '. One loop: ' + (mode.oscillatory ? 'two periods' : 'two times to ' +
        (grow ? 'double' : 'half')) + ', ' + loop.toFixed(2) + ' s.';
      time.max = loop;
      current = 0;
      w.scene.updateMatrixWorld();
      frame(new THREE.Box3().setFromObject(ghost).expandByScalar(0.5 * Math.min(span, peak)),
        new THREE.Vector3(-1.2, 0.55, -1.0), 0.75);
      time.value = 0;
      draw(current);
      render();
    }

    function draw(t) {
      // Each quantity is Re(c e^(lambda t)) with c from the mode's shape.
      var s = mode.real_per_s, om = mode.imag_rad_s;
      var env = amp * Math.exp(s * t), cw = Math.cos(om * t), sw = Math.sin(om * t);
      function re(c) { return env * (c[0] * cw - c[1] * sw); }
      var rv = new THREE.Vector3(re(mode.rotation_n_rad[0]), re(mode.rotation_n_rad[1]), re(mode.rotation_n_rad[2]));
      var angle = rv.length();
      var dq = angle > 0 ? new THREE.Quaternion().setFromAxisAngle(rv.clone().divideScalar(angle), angle)
        : new THREE.Quaternion();
      plane.quaternion.copy(dq.multiply(plane.userData.q0));
      plane.position.set(re(mode.offset_n_m[0]), re(mode.offset_n_m[1]), re(mode.offset_n_m[2]))
        .multiplyScalar(shrink);
      $('time-label').textContent = 't = ' + t.toFixed(2) + ' s of ' + loop.toFixed(2) +
        ' s, played at ' + (loop / 40 * Number(speed.value)).toPrecision(2) + '× real time';
    }

    setSelect.onchange = function () { pick(Number(setSelect.value), mode && mode.name); };
    $('mode-amplitude').onchange = function () { choose(mode.name); };
    return {
      scene: w.scene,
      show: function () {
        if (!set) pick(Math.min(Number(params.get('set')) || 0, data.mode_sets.length - 1), params.get('mode'));
        else choose(mode.name);
      },
      duration: function () { return loop; },
      start: function () { return 0; },
      // A loop plays in 4 s at the speed 10x, whatever its length.
      rate: function () { return loop / 4; },
      draw: draw,
      loops: true
    };
  })();

  // ---- Tabs, time bar, animation -----------------------------------------------------------
  var tab = null, current = 0, playing = false, lastFrame = null;
  var time = $('time'), play = $('play'), speed = $('speed');

  function resize() {
    var wdt = stage.clientWidth, hgt = stage.clientHeight;
    renderer.setSize(wdt, hgt, false);
    camera.aspect = wdt / Math.max(1, hgt);
    camera.updateProjectionMatrix();
  }

  function render() { renderer.render(views[tab].scene, camera); }

  function setTime(t) {
    var v = views[tab];
    current = t;
    time.value = t;
    v.draw(t);
    render();
  }

  function showTab(name) {
    if (!views[name]) name = 'airframe';
    tab = name;
    document.body.dataset.tab = name;
    Array.prototype.forEach.call(document.querySelectorAll('#tabs button'), function (b) {
      b.classList.toggle('active', b.dataset.tab === name);
    });
    resize();
    var v = views[name];
    v.show();
    time.min = v.start ? v.start() : 0;
    time.max = v.duration();
    time.step = 'any';
    setTime(name === 'modes' ? current : Math.min(Math.max(current, time.min), time.max));
  }

  function setPlaying(on) {
    playing = on;
    play.textContent = on ? '❚❚' : '▶';
    play.setAttribute('aria-label', on ? 'pause' : 'play');
    lastFrame = null;
    if (on) window.requestAnimationFrame(tick);
  }

  function tick(now) {
    if (!playing) return;
    if (lastFrame !== null) {
      var v = views[tab];
      var dt = (now - lastFrame) / 1000 * Number(speed.value) * (v.rate ? v.rate() / 10 : 1);
      var t = current + dt;
      if (t > v.duration()) {
        if (v.loops) t = 0; else { t = v.duration(); setPlaying(false); }
      }
      setTime(t);
    }
    lastFrame = now;
    window.requestAnimationFrame(tick);
  }

  Array.prototype.forEach.call(document.querySelectorAll('#tabs button'), function (b) {
    b.onclick = function () { current = 0; showTab(b.dataset.tab); };
  });
  time.oninput = function () { setTime(Number(time.value)); };
  play.onclick = function () { setPlaying(!playing); };
  controls.addEventListener('change', render);
  window.addEventListener('resize', function () { resize(); render(); });

  var first = params.get('tab') || 'flight';
  current = Number(params.get('t')) || 0;
  showTab(first);
  if (first === 'modes' && params.has('tau')) setTime(Number(params.get('tau')) * views.modes.duration());
  setPlaying(params.has('play') ? params.get('play') === '1' : first === 'modes' && !params.has('tau'));
  // selftest=1: every control used once, as a person would (the tests read data-selftest).
  if (params.get('selftest') === '1') {
    var click = function (el) { el.dispatchEvent(new MouseEvent('click', { bubbles: true })); };
    var change = function (el, value) { el.value = value; el.dispatchEvent(new Event('change')); };
    Array.prototype.forEach.call(document.querySelectorAll('#tabs button'), click);
    Array.prototype.forEach.call(document.querySelectorAll('#mode-list button'), click);
    change($('mode-amplitude'), '20');
    Array.prototype.forEach.call($('mode-set').options, function (o) { change($('mode-set'), o.value); });
    click(document.querySelector('#tabs button[data-tab="flight"]'));
    time.value = time.max / 2;
    time.dispatchEvent(new Event('input'));
    $('follow').checked = true;
    click(play);
    click(play);
    document.body.dataset.selftest = $('time-label').textContent;
  }
  // Where the canvas is, for the tests that read the screenshot.
  var rect = renderer.domElement.getBoundingClientRect();
  document.body.dataset.canvas = [rect.left, rect.top, rect.width, rect.height].map(Math.round).join(',');
  document.body.dataset.ready = '1';
})();
