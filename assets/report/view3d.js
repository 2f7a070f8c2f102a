// The report's interactive 3-D views (three.js, bundled as TensegrityThree):
// each structure drawn from its runs' node histories and element forces
// (reports/view3d.hpp), cables in the frames' force colormap, orbit / zoom /
// pan, a second run beside the first, on the structure's shared time
// (report.js: TensegrityReport.bus, TensegrityReport.Transport).
(function () {
  "use strict";
  var R = window.TensegrityReport, data = R.data, Transport = R.Transport;

  function decodeInt16(b64) {
    var bin = atob(b64), n = bin.length >> 1, out = new Int16Array(n);
    for (var i = 0; i < n; ++i) {
      var u = bin.charCodeAt(2 * i) | (bin.charCodeAt(2 * i + 1) << 8);
      out[i] = u >= 32768 ? u - 65536 : u;
    }
    return out;
  }

  // The frames' force colormap: samples computed by the builder from
  // render/colormap.cpp, interpolated linearly here.
  function Colormap(samples) {
    var rgb = samples.map(function (h) { return [1, 3, 5].map(function (k) { return parseInt(h.substr(k, 2), 16); }); });
    this.rgb = function (x) {
      x = Math.max(0, Math.min(1, isFinite(x) ? x : 0)) * (rgb.length - 1);
      var i = Math.min(rgb.length - 2, Math.floor(x)), w = x - i;
      return rgb[i].map(function (c, k) { return Math.round(c + w * (rgb[i + 1][k] - c)); });
    };
    this.css = function (x) { var c = this.rgb(x); return "rgb(" + c[0] + "," + c[1] + "," + c[2] + ")"; };
  }

  function drawColourBar(canvas, v, cmap) {
    var g = canvas.getContext("2d"), w = canvas.width, x0 = 10, x1 = w - 10, y = 14, h = 12;
    g.clearRect(0, 0, w, canvas.height);
    for (var x = x0; x < x1; ++x) { g.fillStyle = cmap.css((x - x0) / (x1 - x0)); g.fillRect(x, y, 1, h); }
    g.fillStyle = "#1d2330";
    g.font = "11px system-ui, sans-serif";
    g.fillText("cable force (" + v.force_unit + ")", x0, 10);
    var lo = v.force_range[0], hi = v.force_range[1];
    v.force_ticks.forEach(function (tick) {
      var px = x0 + (tick * v.force_unit_N - lo) / (hi - lo) * (x1 - x0);
      g.fillRect(px, y + h, 1, 4);
      var text = String(Math.round(tick * 1000) / 1000);
      g.fillText(text, Math.min(x1 - g.measureText(text).width, Math.max(0, px - g.measureText(text).width / 2)), y + h + 15);
    });
  }

  function View3d(el, v) {
    var T = window.TensegrityThree;
    var stage = el.querySelector(".view3d-stage"), canvas = el.querySelector(".view3d-canvas");
    var caseSelect = el.querySelector(".view3d-case"), scaleInput = el.querySelector(".view3d-scale");
    var label = el.querySelector(".frame-label");
    var cmap = new Colormap(v.colormap);
    drawColourBar(el.querySelector(".view3d-colourbar"), v, cmap);
    var nn = v.node_ids.length, segs = v.segments.length, size = v.size || 1;
    var renderer = new T.WebGLRenderer({ canvas: canvas, antialias: true, preserveDrawingBuffer: true });
    renderer.setPixelRatio(window.devicePixelRatio || 1);
    var scene = new T.Scene();
    scene.background = new T.Color(v.colours.background);
    var centre = new T.Vector3(), lo = new T.Vector3(Infinity, Infinity, Infinity), hi = lo.clone().negate();
    for (var i = 0; i < nn; ++i) {
      var p = new T.Vector3(v.xyz[3 * i], v.xyz[3 * i + 1], v.xyz[3 * i + 2]);
      lo.min(p); hi.max(p);
    }
    centre.addVectors(lo, hi).multiplyScalar(0.5);
    var camera = new T.PerspectiveCamera(35, 1.6, size / 1000, size * 100);
    camera.up.set(0, 0, 1);
    var controls = new T.OrbitControls(camera, canvas);
    var besideSelect = el.querySelector(".view3d-beside"), pair = false;
    // The default camera looks from one fixed direction and stands where the
    // structure's box (of both copies side by side, padded by the support
    // boxes) fills the view as far as it can: the nearest position from which
    // every corner lies inside both fields of view, centred between the
    // extreme corners across and up (so a long beam fills the width, a tall
    // tower the height, seen in perspective).
    var viewDir = new T.Vector3(1.1, -1.5, 0.8).normalize(), atHome = true;
    function home() {
      atHome = true;
      var boxLo = lo.clone(), boxHi = hi.clone(), pad = 0.03 * size;
      if (pair) boxHi.setComponent(across, boxHi.getComponent(across) + offset[across]);
      boxLo.subScalar(pad); boxHi.addScalar(pad);
      var centreOfBox = new T.Vector3().addVectors(boxLo, boxHi).multiplyScalar(0.5);
      var right = new T.Vector3().crossVectors(viewDir.clone().negate(), camera.up).normalize();
      var up = new T.Vector3().crossVectors(right, viewDir.clone().negate());
      var tanUp = Math.tan(camera.fov * Math.PI / 360), tanAcross = tanUp * camera.aspect;
      // A corner at (x, y, depth towards the camera) is in view from (cx, cy, D)
      // when |x - cx| <= tan * (D - depth): per axis the nearest D is the mean of
      // the two one-sided bounds, at cx halfway between them.
      var reach = [-Infinity, -Infinity, -Infinity, -Infinity], corner = new T.Vector3();
      for (var c = 0; c < 8; ++c) {
        corner.set(c & 1 ? boxHi.x : boxLo.x, c & 2 ? boxHi.y : boxLo.y, c & 4 ? boxHi.z : boxLo.z).sub(centreOfBox);
        var depth = corner.dot(viewDir), x = corner.dot(right) / tanAcross, y = corner.dot(up) / tanUp;
        reach = [Math.max(reach[0], depth + x), Math.max(reach[1], depth - x),
                 Math.max(reach[2], depth + y), Math.max(reach[3], depth - y)];
      }
      var distance = 1.06 * Math.max((reach[0] + reach[1]) / 2, (reach[2] + reach[3]) / 2) || size;
      var target = centreOfBox.clone().addScaledVector(right, tanAcross * (reach[0] - reach[1]) / 2)
                                      .addScaledVector(up, tanUp * (reach[2] - reach[3]) / 2);
      camera.position.copy(target).addScaledVector(viewDir, distance);
      controls.target.copy(target);
      controls.update();
    }

    var m4 = new T.Matrix4(), q = new T.Quaternion(), unitY = new T.Vector3(0, 1, 0);
    var a = new T.Vector3(), b = new T.Vector3(), d = new T.Vector3(), mid = new T.Vector3(), sc = new T.Vector3();
    var colour = new T.Color(), strutColour = new T.Color(v.colours.strut), slackColour = new T.Color(v.colours.slack);
    var nodeColour = new T.Color(v.colours.node), actuatorColour = new T.Color(v.colours.actuator);
    var positions = new Float32Array(3 * nn);
    var cases = v.cases.map(function (c) {
      return { c: c, disp: decodeInt16(c.disp), force: decodeInt16(c.force) };
    });
    var struts = 0;
    for (var s = 0; s < segs; ++s) if (v.kinds[v.segments[s][2]] === "strut") ++struts;
    var supportCount = v.supported.filter(Boolean).length;
    var material = new T.MeshBasicMaterial();

    // One drawing of the structure, shifted by `offset`: members as instanced
    // cylinders (unit height along y), nodes as spheres, supports as boxes,
    // flat colours so that a cable shows its colormap colour.
    function Figure(offset) {
      var strutMesh = new T.InstancedMesh(new T.CylinderGeometry(1, 1, 1, 10), material, Math.max(1, struts));
      var cableMesh = new T.InstancedMesh(new T.CylinderGeometry(1, 1, 1, 8), material, Math.max(1, segs - struts));
      var nodeMesh = new T.InstancedMesh(new T.SphereGeometry(1, 12, 8), material, Math.max(1, nn));
      var supportMesh = new T.InstancedMesh(new T.BoxGeometry(1, 1, 1), material, Math.max(1, supportCount));
      strutMesh.count = struts; cableMesh.count = segs - struts; nodeMesh.count = nn; supportMesh.count = supportCount;
      var meshes = [strutMesh, cableMesh, nodeMesh, supportMesh];
      meshes.forEach(function (m) { m.frustumCulled = false; scene.add(m); });
      this.show = function (on) { meshes.forEach(function (m) { m.visible = on; }); };
      this.update = function (cs, frame) {
        var c = cs.c, k = Math.min(frame, c.frames - 1);
        var scale = Math.max(0, Number(scaleInput.value) || 0) * c.disp_scale;
        for (var i = 0; i < nn; ++i)
          for (var ax = 0; ax < 3; ++ax)
            positions[3 * i + ax] = v.xyz[3 * i + ax] + offset[ax] + scale * cs.disp[(k * nn + i) * 3 + ax];
        var si = 0, ci = 0, ne = v.kinds.length, r0 = v.force_range[0], r1 = v.force_range[1];
        for (var s = 0; s < segs; ++s) {
          var seg = v.segments[s], e = seg[2], strut = v.kinds[e] === "strut";
          a.fromArray(positions, 3 * seg[0]); b.fromArray(positions, 3 * seg[1]);
          d.subVectors(b, a);
          var len = d.length();
          mid.addVectors(a, b).multiplyScalar(0.5);
          q.setFromUnitVectors(unitY, len > 0 ? d.divideScalar(len) : unitY);
          var radius = (strut ? 0.0065 : 0.0032) * size;
          m4.compose(mid, q, sc.set(radius, len, radius));
          var force = cs.force[k * ne + e] * c.force_scale;
          if (strut) colour.copy(strutColour);
          else if (!(force > 0)) colour.copy(slackColour);
          else { var rgb = cmap.rgb((force - r0) / (r1 - r0)); colour.setRGB(rgb[0] / 255, rgb[1] / 255, rgb[2] / 255, T.SRGBColorSpace); }
          var mesh = strut ? strutMesh : cableMesh, idx = strut ? si++ : ci++;
          mesh.setMatrixAt(idx, m4);
          mesh.setColorAt(idx, colour);
        }
        var actuated = {};
        c.actuators.forEach(function (n) { actuated[n] = true; });
        var bi = 0;
        for (var n = 0; n < nn; ++n) {
          a.fromArray(positions, 3 * n);
          var r = (actuated[n] ? 0.016 : 0.0105) * size;
          m4.compose(a, q.identity(), sc.set(r, r, r));
          nodeMesh.setMatrixAt(n, m4);
          nodeMesh.setColorAt(n, actuated[n] ? actuatorColour : nodeColour);
          if (v.supported[n]) {
            var box = 0.03 * size;
            m4.compose(a, q.identity(), sc.set(box, box, box));
            supportMesh.setMatrixAt(bi, m4);
            supportMesh.setColorAt(bi++, strutColour);
          }
        }
        meshes.forEach(function (m) {
          m.instanceMatrix.needsUpdate = true;
          if (m.instanceColor) m.instanceColor.needsUpdate = true;
        });
      };
    }

    // A second run beside the first, across the structure's narrower
    // horizontal extent, at the same time.
    var across = hi.x - lo.x <= hi.y - lo.y ? 0 : 1;
    var offset = [0, 0, 0];
    offset[across] = (across === 0 ? hi.x - lo.x : hi.y - lo.y) + 0.3 * size;
    var main = new Figure([0, 0, 0]), beside = new Figure(offset);
    beside.show(false);
    var current = Math.max(0, caseSelect.selectedIndex), other = -1, frame = 0;
    var frameTimes = [];

    function rebuildTimes() {
      var c = cases[current].c;
      frameTimes.length = 0;
      for (var k = 0; k < c.frames; ++k) frameTimes.push(c.t0 + k / v.fps);
    }

    // Beside mode names each copy: a label over the top of its box, placed
    // where the camera projects that point.
    var copyLabels = [0, 1].map(function () {
      var d = document.createElement("div");
      d.className = "view3d-copy-label";
      d.hidden = true;
      stage.appendChild(d);
      return d;
    });
    function placeCopyLabels() {
      [[current, [0, 0, 0]], [other, offset]].forEach(function (pairOf, i) {
        var d = copyLabels[i];
        d.hidden = other < 0;
        if (d.hidden) return;
        d.textContent = cases[pairOf[0]].c.title;
        var p = new T.Vector3(centre.x + pairOf[1][0], centre.y + pairOf[1][1], hi.z + pairOf[1][2]).project(camera);
        var w = canvas.clientWidth, h = canvas.clientHeight, lw = d.offsetWidth, lh = d.offsetHeight;
        // just above the copy's top, kept inside the canvas
        var x = Math.min(Math.max((p.x + 1) / 2 * w, lw / 2 + 2), w - lw / 2 - 2);
        var y = Math.min(Math.max((1 - p.y) / 2 * h - lh - 4, 2), h - lh - 2);
        d.style.left = (x + canvas.offsetLeft) + "px";
        d.style.top = (y + canvas.offsetTop) + "px";
      });
    }

    function draw() {
      var c = cases[current].c, k = Math.min(frame, c.frames - 1);
      main.update(cases[current], k);
      if (other >= 0) beside.update(cases[other], k);
      renderer.render(scene, camera);
      placeCopyLabels();
      label.textContent = "t = " + frameTimes[k].toFixed(2) + " s, frame " + (k + 1) + " / " + c.frames;
      el.dataset.frame = String(k);
    }

    function resize() {
      var w = Math.max(200, Math.floor(stage.clientWidth || 600)), h = Math.round(Math.min(500, Math.max(240, 0.58 * w)));
      renderer.setSize(w, h, false);
      camera.aspect = w / h;
      camera.updateProjectionMatrix();
      if (atHome) home();  // refitted to the new shape until the reader turns the view
      draw();
    }

    home();
    rebuildTimes();
    var transport = new Transport(el, frameTimes, v.fps, function (k) { frame = k; draw(); }, v.sync);
    besideSelect.addEventListener("change", function () {
      other = Number(besideSelect.value);
      beside.show(other >= 0);
      if (pair !== other >= 0) { pair = other >= 0; home(); }
      draw();
    });
    controls.addEventListener("change", draw);
    controls.addEventListener("start", function () { atHome = false; });
    caseSelect.addEventListener("change", function () {
      var t = frameTimes[frame];
      current = caseSelect.selectedIndex;
      rebuildTimes();
      transport.apply(t);
    });
    scaleInput.addEventListener("input", draw);
    el.querySelector(".view3d-reset").addEventListener("click", function () { home(); draw(); });
    window.addEventListener("resize", resize);
    if (window.ResizeObserver) new ResizeObserver(function () { resize(); }).observe(stage);
    resize();
    transport.go(0, false);
  }

  // Each view is built when it comes near the screen (a WebGL context per
  // view, none made only to probe): opening the page costs no WebGL work.
  function build(el) {
    if (el.dataset.ready) return;
    var v = data.views[el.dataset.view3d];
    if (!v) throw new Error("no data for 3-D view " + el.dataset.view3d);
    try {
      if (!window.TensegrityThree) throw new Error("no three.js");
      View3d(el, v);
      el.dataset.ready = "true";
    } catch (e) {
      el.querySelector(".view3d-stage").textContent = "This browser offers no WebGL: the 3-D view cannot be drawn.";
      el.dataset.ready = "no-webgl";
    }
  }
  var views = document.querySelectorAll(".view3d[data-view3d]");
  views.forEach(function (el) { if (!data.views[el.dataset.view3d]) throw new Error("no data for 3-D view " + el.dataset.view3d); });
  if (window.IntersectionObserver) {
    var near = new IntersectionObserver(function (entries) {
      entries.forEach(function (e) {
        if (!e.isIntersecting) return;
        near.unobserve(e.target);
        build(e.target);
      });
    }, { rootMargin: "800px 0px" });
    views.forEach(function (el) { near.observe(el); });
  } else {
    views.forEach(build);
  }
  window.addEventListener("beforeprint", function () { views.forEach(build); });

  document.body.dataset.reportReady = "true";
})();
