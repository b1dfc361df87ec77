// The studio's page (nurnie serve): the orbit view of the ship, the panel of
// the style's parameters, the seed, the layout, the statistics, the style's
// errors and the downloads. Plain JavaScript for three.js r111 (Debian's
// libjs-three), no build step. Every request carries the page's token.
//
// The ship comes as an instanced glb (EXT_mesh_gpu_instancing). r111's
// GLTFLoader does not read that extension, so the placements are read here
// from the loader's own parser (its accessors) and each instanced node
// becomes a THREE.InstancedMesh: a ship of millions of triangles is a few
// thousand draw calls' worth of shapes, not one mesh per placement.
(function () {
  "use strict";

  var token = window.NURNIE_TOKEN;
  var RUN_DELAY_MS = 250; // a re-run this long after the last change
  var POLL_MS = 150;

  // What the tests (and a curious user's console) read of the page.
  var studio = (window.studio = {
    shown: 0, // the generation drawn
    onScreen: 0, // the generation whose frame the browser has shown
    loading: 0,
    request: 0,
    errorShown: false,
    stats: null,
    style: null,
    renders: 0,
    inputError: "",
    lastState: null,
    timing: null, // the shown ship's: seconds to fetch and parse, to place, to draw
  });

  function url(path, extra) {
    return path + "?t=" + encodeURIComponent(token) + (extra || "");
  }
  function $(id) {
    return document.getElementById(id);
  }

  // ---- the orbit view ----

  var view = $("view");
  // Without a GPU (Chromium's SwiftShader, as in the tests) multisampling
  // multiplies the cost of every frame of a large ship: drawn without it.
  function softwareGL() {
    var gl = document.createElement("canvas").getContext("webgl");
    var info = gl && gl.getExtension("WEBGL_debug_renderer_info");
    var name = info ? String(gl.getParameter(info.UNMASKED_RENDERER_WEBGL)) : "";
    return /swiftshader|llvmpipe|software/i.test(name);
  }
  studio.softwareGL = softwareGL();
  var renderer = new THREE.WebGLRenderer({ antialias: !studio.softwareGL, preserveDrawingBuffer: true });
  renderer.setPixelRatio(window.devicePixelRatio || 1);
  renderer.gammaOutput = true; // r111: the glb's colours are linear
  renderer.gammaFactor = 2.2;
  view.insertBefore(renderer.domElement, view.firstChild);
  var scene = new THREE.Scene();
  scene.background = new THREE.Color(0x2b2f38);
  var camera = new THREE.PerspectiveCamera(35, 1, 0.1, 10000);
  scene.add(new THREE.HemisphereLight(0xffffff, 0x30303a, 0.35));
  var sun = new THREE.DirectionalLight(0xffffff, 0.6);
  sun.position.set(0.5, 1, 0.8);
  camera.add(sun); // lit from over the viewer's shoulder, wherever it turns
  scene.add(camera);
  var controls = new THREE.OrbitControls(camera, renderer.domElement);
  controls.addEventListener("change", render);
  var ship = null;
  var framed = false;
  var bounds = null;

  // Frames are drawn on demand, at most one per animation frame however
  // many changes ask for one (a large ship in software GL takes seconds).
  var frameAsked = 0;
  function draw() {
    if (frameAsked) cancelAnimationFrame(frameAsked);
    frameAsked = 0;
    renderer.render(scene, camera);
    studio.renders++;
  }
  function render() {
    if (!frameAsked) frameAsked = requestAnimationFrame(draw);
  }
  studio.render = draw;

  function resize() {
    var w = view.clientWidth || 1,
      h = view.clientHeight || 1;
    renderer.setSize(w, h, false);
    camera.aspect = w / h;
    camera.updateProjectionMatrix();
    render();
  }
  window.addEventListener("resize", resize);
  // the error box above the view takes its room and gives it back
  if (window.ResizeObserver) new ResizeObserver(resize).observe(view);

  function fit() {
    if (!bounds || bounds.isEmpty()) return;
    var c = bounds.getCenter(new THREE.Vector3());
    var r = bounds.getSize(new THREE.Vector3()).length() / 2 || 1;
    var d = r / Math.sin((camera.fov * Math.PI) / 360);
    camera.near = d / 100;
    camera.far = d * 10;
    camera.position.copy(c).add(new THREE.Vector3(0.75, 0.55, 1).normalize().multiplyScalar(d * 0.7));
    camera.updateProjectionMatrix();
    controls.target.copy(c);
    controls.update();
    render();
  }
  $("fit").addEventListener("click", fit);

  // A component of an accessor, scaled back when it is a normalized integer.
  function component(attr, i, k) {
    var x = attr.array[i * attr.itemSize + k];
    if (!attr.normalized) return x;
    var a = attr.array;
    if (a instanceof Int8Array) return Math.max(x / 127, -1);
    if (a instanceof Uint8Array) return x / 255;
    if (a instanceof Int16Array) return Math.max(x / 32767, -1);
    if (a instanceof Uint16Array) return x / 65535;
    return x;
  }

  // Each node with EXT_mesh_gpu_instancing becomes InstancedMeshes; returns
  // a promise that ends when all are in place. Bounds grow by the placements.
  function expandInstances(gltf, box) {
    var parser = gltf.parser,
      nodes = parser.json.nodes || [];
    var jobs = [];
    nodes.forEach(function (node, index) {
      var ext = node.extensions && node.extensions.EXT_mesh_gpu_instancing;
      if (!ext || !ext.attributes) return;
      var a = ext.attributes;
      var want = [
        a.TRANSLATION !== undefined ? parser.getDependency("accessor", a.TRANSLATION) : null,
        a.ROTATION !== undefined ? parser.getDependency("accessor", a.ROTATION) : null,
        a.SCALE !== undefined ? parser.getDependency("accessor", a.SCALE) : null,
        parser.getDependency("node", index),
      ];
      jobs.push(
        Promise.all(want).then(function (got) {
          place(got[0], got[1], got[2], got[3], box);
        })
      );
    });
    return Promise.all(jobs);
  }

  function place(tr, rot, sc, object, box) {
    var count = (tr || rot || sc).count;
    var meshes = [];
    object.traverse(function (o) {
      if (o.isMesh && !o.isInstancedMesh) meshes.push(o);
    });
    var m = new THREE.Matrix4(),
      p = new THREE.Vector3(),
      q = new THREE.Quaternion(),
      s = new THREE.Vector3(),
      w = new THREE.Vector3();
    meshes.forEach(function (mesh) {
      var im = new THREE.InstancedMesh(mesh.geometry, mesh.material, count);
      im.position.copy(mesh.position);
      im.quaternion.copy(mesh.quaternion);
      im.scale.copy(mesh.scale);
      im.name = mesh.name;
      var parent = mesh.parent;
      parent.add(im);
      parent.remove(mesh);
      im.updateMatrixWorld(true);
      for (var i = 0; i < count; i++) {
        if (tr) p.set(component(tr, i, 0), component(tr, i, 1), component(tr, i, 2));
        else p.set(0, 0, 0);
        if (rot) q.set(component(rot, i, 0), component(rot, i, 1), component(rot, i, 2), component(rot, i, 3));
        else q.set(0, 0, 0, 1);
        if (sc) s.set(component(sc, i, 0), component(sc, i, 1), component(sc, i, 2));
        else s.set(1, 1, 1);
        m.compose(p, q, s);
        im.setMatrixAt(i, m);
        box.expandByPoint(w.copy(p).applyMatrix4(im.matrixWorld));
      }
      im.instanceMatrix.needsUpdate = true;
    });
  }

  function plainBounds(root, box) {
    root.updateMatrixWorld(true);
    root.traverse(function (o) {
      if (!o.isMesh || o.isInstancedMesh) return;
      if (!o.geometry.boundingBox) o.geometry.computeBoundingBox();
      box.union(o.geometry.boundingBox.clone().applyMatrix4(o.matrixWorld));
    });
  }

  function dispose(root) {
    root.traverse(function (o) {
      if (o.geometry) o.geometry.dispose();
      if (o.material) [].concat(o.material).forEach(function (mt) { mt.dispose(); });
    });
  }

  var loader = new THREE.GLTFLoader();

  function loadShip(gen) {
    var t0 = performance.now(), t1, t2;
    studio.loading = gen;
    setStatus("loading the ship…");
    loader.load(
      url("/out/view.glb", "&g=" + gen),
      function (gltf) {
        t1 = performance.now();
        var box = new THREE.Box3();
        plainBounds(gltf.scene, box);
        expandInstances(gltf, box).then(
          function () {
            if (gen !== studio.loading) return dispose(gltf.scene); // a newer one is on its way
            t2 = performance.now();
            // The old ship goes after the new one is drawn: its materials'
            // shader programs are the new ones' too, and disposing first
            // would have them compiled again (seconds, in software GL).
            var old = ship;
            if (old) scene.remove(old);
            ship = gltf.scene;
            scene.add(ship);
            bounds = box;
            if (!framed) {
              framed = true;
              fit();
            }
            draw();
            // one pixel read back: the frame drawn, not only queued (finish()
            // does not wait in Chromium)
            var gl = renderer.getContext();
            gl.readPixels(0, 0, 1, 1, gl.RGBA, gl.UNSIGNED_BYTE, new Uint8Array(4));
            if (old) dispose(old);
            var now = performance.now();
            studio.timing = { load: (t1 - t0) / 1000, place: (t2 - t1) / 1000, draw: (now - t2) / 1000,
                              sinceChange: studio.changedAt ? (now - studio.changedAt) / 1000 : null,
                              seen: (t0 - (studio.changedAt || t0)) / 1000 };
            studio.shown = gen;
            studio.loading = 0;
            setStatus("ship " + gen + " shown");
            // The layout and the statistics after the frame that shows the
            // ship: a large layout's drawing would hold that frame back.
            requestAnimationFrame(function () {
              studio.onScreen = gen;
              studio.timing.onScreen = studio.changedAt ? (performance.now() - studio.changedAt) / 1000 : null;
              setTimeout(function () {
                $("layout-img").src = url("/out/layout.svg", "&g=" + gen);
                loadStats(gen);
              }, 0);
            });
          },
          failLoad
        );
      },
      undefined,
      failLoad
    );
  }

  function failLoad(e) {
    studio.loading = 0;
    setStatus("cannot load the ship: " + (e && e.message ? e.message : e));
  }

  // ---- statistics ----

  function loadStats(gen) {
    fetch(url("/out/stats.json", "&g=" + gen))
      .then(function (r) { return r.ok ? r.json() : null; })
      .then(function (st) {
        if (!st || gen !== studio.shown) return;
        studio.stats = st;
        var body = $("stats-table").tBodies[0];
        body.textContent = "";
        function row(k, v, cls, id) {
          var tr = body.insertRow();
          if (cls) tr.className = cls;
          if (id) tr.id = id;
          tr.insertCell().textContent = k;
          tr.insertCell().textContent = v === undefined ? "" : typeof v === "number" ? v.toLocaleString("en") : v;
        }
        row("triangles", st.triangles, null, "stat-triangles");
        row("vertices", st.vertices, null, "stat-vertices");
        row("sub-panels", st.panels, null, "stat-panels");
        if (st.pipes !== undefined) row("pipes", st.pipes);
        if (st.pipe_length !== undefined) row("pipe length", Math.round(st.pipe_length));
        [["kinds", "shapes by kind"], ["rules", "rules applied"]].forEach(function (g) {
          var t = st[g[0]];
          if (!t || !Object.keys(t).length) return;
          row(g[1], undefined, "head");
          Object.keys(t).sort().forEach(function (k) { row(k, t[k]); });
        });
        if (st.nodes) row("nodes", st.nodes.length);
      });
  }

  // ---- the panel ----

  var values = {}; // what the page sets: name -> value
  var runTimer = null;
  var seedInput = $("seed");

  function setStatus(t) {
    $("status").textContent = t;
  }

  function step(p) {
    if (p.integer) return 1;
    var span = p.max - p.min;
    if (!(span > 0)) return "any";
    var st = Math.pow(10, Math.floor(Math.log10(span / 200)));
    return st;
  }

  function numberControl(p, get, set) {
    var row = document.createElement("div");
    row.className = "row";
    var slider = document.createElement("input");
    slider.type = "range";
    var lo = p.min, hi = p.max, v = get();
    if (v < lo) lo = v;
    if (v > hi) hi = v;
    slider.min = lo;
    slider.max = hi;
    slider.step = step(p);
    slider.value = v;
    var field = document.createElement("input");
    field.type = "number";
    field.step = "any";
    field.value = v;
    slider.addEventListener("input", function () {
      field.value = slider.value;
      set(Number(slider.value));
    });
    field.addEventListener("change", function () {
      if (field.value === "") return;
      slider.value = field.value;
      set(Number(field.value));
    });
    row.appendChild(slider);
    row.appendChild(field);
    return row;
  }

  function control(p) {
    var div = document.createElement("div");
    div.className = "param";
    div.dataset.name = p.name;
    var label = document.createElement("label");
    label.textContent = p.name;
    if (p.range) {
      var hint = document.createElement("span");
      hint.className = "hint";
      hint.textContent = p.range[1] === null ? "≥ " + p.range[0] : p.range[0] + " – " + p.range[1];
      label.appendChild(hint);
    }
    div.appendChild(label);
    var cur = values[p.name] !== undefined ? values[p.name] : p.default;
    function set(v) {
      values[p.name] = v;
      schedule();
    }
    if (p.kind === "number") {
      div.appendChild(numberControl(p, function () { return cur; }, set));
    } else if (p.kind === "list") {
      var list = cur.slice();
      list.forEach(function (x, i) {
        div.appendChild(
          numberControl(p, function () { return list[i]; }, function (v) {
            list[i] = v;
            set(list.slice());
          })
        );
      });
    } else if (p.kind === "boolean") {
      var box = document.createElement("input");
      box.type = "checkbox";
      box.checked = !!cur;
      box.addEventListener("change", function () { set(box.checked); });
      label.insertBefore(box, label.firstChild);
    } else if (p.choices) {
      var sel = document.createElement("select");
      p.choices.forEach(function (c) {
        var o = document.createElement("option");
        o.value = o.textContent = c;
        sel.appendChild(o);
      });
      sel.value = cur;
      sel.addEventListener("change", function () { set(sel.value); });
      div.appendChild(sel);
    } else {
      var text = document.createElement("input");
      text.type = "text";
      text.value = cur;
      text.addEventListener("change", function () { set(text.value); });
      div.appendChild(text);
    }
    return div;
  }

  function loadStyle() {
    return fetch(url("/api/style"))
      .then(function (r) { return r.json(); })
      .then(function (st) {
        studio.style = st;
        // a style that does not load keeps the panel it had; the run's error
        // says why, with its file and line
        if (st.error && !(st.params || []).length) setStatus("the style does not load");
        $("style-name").textContent = (st.name || "") + (st.description ? " — " + st.description : "");
        var form = $("params");
        form.textContent = "";
        var names = {};
        (st.params || []).forEach(function (p) {
          names[p.name] = true;
          form.appendChild(control(p));
        });
        // a save may have dropped a parameter the page had set
        Object.keys(values).forEach(function (k) { if (!names[k]) delete values[k]; });
      });
  }

  function schedule() {
    studio.changedAt = performance.now();
    clearTimeout(runTimer);
    runTimer = setTimeout(run, RUN_DELAY_MS);
  }

  function run() {
    var seed = Math.max(0, Math.floor(Number(seedInput.value) || 0));
    fetch(url("/api/run"), {
      method: "POST",
      headers: { "Content-Type": "application/json" },
      body: JSON.stringify({ seed: seed, params: values }),
    })
      .then(function (r) {
        return r.json().then(function (j) { return { ok: r.ok, j: j }; });
      })
      .then(function (a) {
        var box = $("input-error");
        if (!a.ok) {
          studio.inputError = a.j.error || "refused";
          box.textContent = studio.inputError;
          box.hidden = false;
          return;
        }
        studio.inputError = "";
        box.hidden = true;
        studio.request = a.j.gen;
      });
  }

  function moveSeed(d) {
    seedInput.value = Math.max(0, (Math.floor(Number(seedInput.value)) || 0) + d);
    schedule();
  }
  $("seed-prev").addEventListener("click", function () { moveSeed(-1); });
  $("seed-next").addEventListener("click", function () { moveSeed(1); });
  seedInput.addEventListener("change", schedule);

  // ---- downloads ----

  var wanted = null; // the format asked for, until it is ready

  function save(path) {
    var a = document.createElement("a");
    a.href = url(path);
    a.download = "";
    document.body.appendChild(a);
    a.click();
    a.remove();
  }

  function download(fmt) {
    if (fmt === "view") return save("/out/view.glb");
    wanted = fmt;
    $("download-status").textContent = "making the " + fmt + "…";
    fetch(url("/api/export"), { method: "POST", body: JSON.stringify({ format: fmt }) });
  }
  Array.prototype.forEach.call(document.querySelectorAll("#downloads button"), function (b) {
    b.addEventListener("click", function () { download(b.dataset.format); });
  });

  function checkDownload(st) {
    if (!wanted) return;
    if (st.exports[wanted]) {
      save("/out/ship." + wanted);
      if (wanted === "obj") save("/out/ship.mtl");
      $("download-status").textContent = "";
      wanted = null;
    } else if (st.error && st.error.kind === wanted) {
      $("download-status").textContent = "the " + wanted + " failed";
      wanted = null;
    } else if (!st.running && !st.waiting) {
      fetch(url("/api/export"), { method: "POST", body: JSON.stringify({ format: wanted }) });
    }
  }

  // ---- following the server ----

  var styleVersion = -1;

  function poll() {
    fetch(url("/api/state"))
      .then(function (r) { return r.json(); })
      .then(function (st) {
        studio.lastState = st;
        if (st.style !== styleVersion) {
          styleVersion = st.style;
          loadStyle();
        }
        var busy = st.running && st.kind === "view";
        $("progress").hidden = !st.running && !st.waiting;
        $("bar").style.width = Math.round((st.running ? st.progress : 0) * 100) + "%";
        if (busy) setStatus("running (" + Math.round(st.progress * 100) + "%)");
        var err = st.error && st.error.kind === "view" && st.error.gen > st.shown ? st.error : null;
        $("error").hidden = !err;
        if (err) $("error-text").textContent = err.text;
        studio.errorShown = !!err;
        if (st.shown && st.shown !== studio.shown && st.shown !== studio.loading) loadShip(st.shown);
        checkDownload(st);
      })
      .catch(function () { setStatus("the studio does not answer (stopped?)"); })
      .then(function () { setTimeout(poll, POLL_MS); });
  }

  // The page starts from what the server last ran (a reload keeps the panel).
  fetch(url("/api/state"))
    .then(function (r) { return r.json(); })
    .then(function (st) {
      seedInput.value = st.seed;
      values = st.values || {};
      resize();
      poll();
    });
})();
