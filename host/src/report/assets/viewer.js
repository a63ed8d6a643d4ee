// The report's 3D viewer and its page behaviour: the cleaned cloud and the mesh (mesh.glb) with
// the camera ring around them, on three.js r111 and its OrbitControls and GLTFLoader (inlined
// before this script); the shots' lightbox. What it drew goes into #selftest as JSON, which the
// browser test reads.
(function () {
  'use strict';
  var selftest = { ready: false, points: 0, meshTriangles: 0, views: 0, webgl: false };

  function publish() {
    var plots = {};
    document.querySelectorAll('svg.chart').forEach(function (svg) {
      plots[svg.id] = {
        count: Number(svg.getAttribute('data-count')),
        drawn: svg.querySelectorAll('.point, .bar').length
      };
    });
    var images = document.querySelectorAll('.sheet img');
    var loaded = 0;
    images.forEach(function (img) { if (img.complete && img.naturalWidth > 0) loaded++; });
    var canvas = document.querySelector('#viewer canvas');
    if (canvas) {
      var r = canvas.getBoundingClientRect();
      selftest.canvas = { x: r.left + window.scrollX, y: r.top + window.scrollY,
                          width: r.width, height: r.height };
    }
    var spin = document.getElementById('spin');
    selftest.spin = spin ? spin.complete && spin.naturalWidth > 0 : null;
    selftest.plots = plots;
    selftest.pageWidth = document.documentElement.scrollWidth;
    selftest.windowWidth = window.innerWidth;
    selftest.thumbnails = images.length;
    selftest.thumbnailsLoaded = loaded;
    selftest.errors = window.reportErrors || [];
    selftest.requests = performance.getEntriesByType('resource')
        .map(function (e) { return e.name; })
        .filter(function (name) { return name.indexOf('data:') !== 0; });
    document.getElementById('selftest').textContent = JSON.stringify(selftest);
  }

  function lightbox() {
    var box = document.getElementById('lightbox');
    if (!box) return;
    document.querySelectorAll('.sheet figure').forEach(function (figure) {
      figure.addEventListener('click', function () {
        var img = figure.querySelector('img');
        if (!img) return;
        box.querySelector('img').src = img.src;
        box.querySelector('p').innerHTML = figure.querySelector('figcaption').innerHTML;
        box.hidden = false;
      });
    });
    box.addEventListener('click', function () { box.hidden = true; });
  }

  function decode(base64) {
    var text = atob(base64);
    var bytes = new Uint8Array(text.length);
    for (var i = 0; i < text.length; i++) bytes[i] = text.charCodeAt(i);
    return bytes;
  }

  function makeCloud(c) {
    var quantised = new Uint16Array(decode(c.positions).buffer);
    var rgb = decode(c.colors);
    var positions = new Float32Array(quantised.length);
    for (var i = 0; i < quantised.length; i += 3) {
      for (var a = 0; a < 3; a++) {
        positions[i + a] = c.min[a] + quantised[i + a] / 65535 * (c.max[a] - c.min[a]);
      }
    }
    var colors = new Float32Array(rgb.length);
    for (var j = 0; j < rgb.length; j++) colors[j] = rgb[j] / 255;
    var geometry = new THREE.BufferGeometry();
    geometry.setAttribute('position', new THREE.BufferAttribute(positions, 3));
    geometry.setAttribute('color', new THREE.BufferAttribute(colors, 3));
    geometry.computeBoundingBox();
    var material = new THREE.PointsMaterial({ size: 2, sizeAttenuation: false,
                                              vertexColors: THREE.VertexColors });
    return new THREE.Points(geometry, material);
  }

  // One frustum per registered view, `depth` long: green on its commanded angle, red at 1° off
  // or more, grey when its angle is unknown.
  function makeFrustums(views, depth) {
    var positions = [], colors = [];
    views.forEach(function (v) {
      var c = new THREE.Vector3().fromArray(v.center);
      var x = new THREE.Vector3().fromArray(v.axes[0]);
      var y = new THREE.Vector3().fromArray(v.axes[1]);
      var z = new THREE.Vector3().fromArray(v.axes[2]);
      var corners = [[-1, -1], [1, -1], [1, 1], [-1, 1]].map(function (s) {
        return c.clone().addScaledVector(z, depth)
            .addScaledVector(x, s[0] * v.half_width * depth)
            .addScaledVector(y, s[1] * v.half_height * depth);
      });
      var color = new THREE.Color(0x888888);
      if (v.angle_error_deg !== null) {
        var t = Math.min(1, Math.abs(v.angle_error_deg));
        color.setRGB(0.1 + 0.8 * t, 0.7 * (1 - t) + 0.1, 0.15);
      }
      for (var i = 0; i < 4; i++) {
        [c, corners[i], corners[i], corners[(i + 1) % 4]].forEach(function (p) {
          positions.push(p.x, p.y, p.z);
          colors.push(color.r, color.g, color.b);
        });
      }
    });
    var geometry = new THREE.BufferGeometry();
    geometry.setAttribute('position', new THREE.Float32BufferAttribute(positions, 3));
    geometry.setAttribute('color', new THREE.Float32BufferAttribute(colors, 3));
    return new THREE.LineSegments(geometry,
                                  new THREE.LineBasicMaterial({ vertexColors: THREE.VertexColors }));
  }

  function niceLength(value) {
    var power = Math.pow(10, Math.floor(Math.log10(value)));
    var steps = [1, 2, 5, 10];
    for (var i = 0; i < steps.length; i++) if (steps[i] * power >= value) return steps[i] * power;
    return 10 * power;
  }

  function viewer(data) {
    var holder = document.getElementById('viewer');
    var renderer;
    try {
      renderer = new THREE.WebGLRenderer({ antialias: true, preserveDrawingBuffer: true });
    } catch (e) {
      holder.insertAdjacentHTML('beforeend', '<p class="failure">This browser has no WebGL: ' +
                                'the 3D view cannot be shown.</p>');
      return;
    }
    selftest.webgl = true;
    renderer.setPixelRatio(window.devicePixelRatio || 1);
    holder.insertBefore(renderer.domElement, holder.firstChild);
    var scene = new THREE.Scene();
    scene.background = new THREE.Color(0xf3f4f6);
    scene.add(new THREE.HemisphereLight(0xffffff, 0x555555, 0.9));
    var sun = new THREE.DirectionalLight(0xffffff, 0.6);
    sun.position.set(1, -1, 2);
    scene.add(sun);
    var camera = new THREE.PerspectiveCamera(35, 1, 0.01, 1e7);
    camera.up.set(0, 0, 1);  // the platter's axis
    var controls = new THREE.OrbitControls(camera, renderer.domElement);

    var box = new THREE.Box3();
    var cloud = null, mesh = null;
    if (data.cloud) {
      cloud = makeCloud(data.cloud);
      scene.add(cloud);
      box.union(cloud.geometry.boundingBox);
      selftest.points = data.cloud.count;
      selftest.cloudKind = data.cloud.kind;
    }
    var centre = box.isEmpty() ? new THREE.Vector3() : box.getCenter(new THREE.Vector3());
    var size = box.isEmpty() ? 1 : box.getSize(new THREE.Vector3()).length();
    var ringRadius = 0;
    data.views.forEach(function (v) {
      ringRadius += new THREE.Vector3().fromArray(v.center).distanceTo(centre) / data.views.length;
    });
    var frustums = null;
    if (data.views.length) {
      frustums = makeFrustums(data.views, 0.12 * Math.max(ringRadius, size));
      scene.add(frustums);
      selftest.views = data.views.length;
    }
    var axes = new THREE.AxesHelper(0.35 * size);
    axes.position.set(centre.x, centre.y, box.isEmpty() ? 0 : box.min.z);
    scene.add(axes);

    function frame() {
      var distance = 0.9 * size / Math.tan(camera.fov * Math.PI / 360);
      controls.target.copy(centre);
      camera.position.copy(centre).add(new THREE.Vector3(0.8, -0.9, 0.55).normalize()
                                                                      .multiplyScalar(distance));
      camera.near = distance / 1000;
      camera.far = distance * 100;
      camera.updateProjectionMatrix();
      controls.update();
      controls.saveState();
    }
    frame();

    var bar = document.getElementById('scale-bar');
    function scaleBar() {
      var height = renderer.domElement.clientHeight;
      var distance = camera.position.distanceTo(controls.target);
      var pixelsPerUnit = height / (2 * distance * Math.tan(camera.fov * Math.PI / 360));
      var length = niceLength(100 / pixelsPerUnit);
      bar.querySelector('span').style.width = (length * pixelsPerUnit).toFixed(0) + 'px';
      var unit = data.units === 'mm' ? ' mm' : ' units';
      bar.querySelector('b').textContent = String(Number(length.toPrecision(3))) + unit;
    }

    function resize() {
      var width = holder.clientWidth;
      var height = Math.max(240, Math.min(window.innerHeight * 0.7, width * 0.7));
      renderer.setSize(width, height);
      camera.aspect = width / height;
      camera.updateProjectionMatrix();
    }
    window.addEventListener('resize', resize);
    resize();

    function show(which) {
      if (cloud) cloud.visible = which === 'cloud' || !mesh;
      if (mesh) mesh.visible = which === 'mesh' || !cloud;
    }
    document.querySelectorAll('input[name=show]').forEach(function (radio) {
      radio.addEventListener('change', function () { show(radio.value); });
    });
    var meshChoice = document.querySelector('input[name=show][value=mesh]');
    meshChoice.disabled = !data.glb;
    document.getElementById('point-size').addEventListener('input', function (e) {
      if (cloud) cloud.material.size = Number(e.target.value);
    });
    document.getElementById('show-cameras').addEventListener('change', function (e) {
      if (frustums) frustums.visible = e.target.checked;
    });
    document.getElementById('auto-spin').addEventListener('change', function (e) {
      controls.autoRotate = e.target.checked;
    });
    document.getElementById('reset-view').addEventListener('click', function () { controls.reset(); });

    function loop() {
      controls.update();
      renderer.render(scene, camera);
      scaleBar();
      requestAnimationFrame(loop);
    }

    if (data.glb) {
      new THREE.GLTFLoader().parse(decode(data.glb).buffer, '', function (gltf) {
        mesh = gltf.scene;
        mesh.scale.setScalar(data.glb_units_per_metre);
        // The GLB stands on glTF's +y (its root node turns the platter's axis to it); this view
        // stands on +z: a quarter turn back about x.
        mesh.rotation.x = Math.PI / 2;
        mesh.traverse(function (o) {
          if (!o.isMesh) return;
          // Photographs' colours as they are, as the points and vertex colours are drawn (no
          // sRGB decoding, since the output is not encoded either).
          if (o.material.map) {
            o.material.map.encoding = THREE.LinearEncoding;
            o.material.needsUpdate = true;
          }
          var g = o.geometry;
          selftest.meshTriangles += (g.index ? g.index.count : g.attributes.position.count) / 3;
        });
        scene.add(mesh);
        if (!cloud) document.querySelector('input[name=show][value=mesh]').checked = true;
        show(document.querySelector('input[name=show]:checked').value);
        renderer.render(scene, camera);
        selftest.ready = true;
        publish();
      }, function (error) {
        window.reportErrors.push('mesh.glb: ' + error);
        selftest.ready = true;
        publish();
      });
    } else {
      selftest.ready = true;
    }
    renderer.render(scene, camera);
    requestAnimationFrame(loop);
  }

  lightbox();
  var element = document.getElementById('viewer-data');
  if (element && typeof THREE !== 'undefined') {
    try {
      viewer(JSON.parse(element.textContent));
    } catch (e) {
      window.reportErrors.push('viewer: ' + e.message);
      selftest.ready = true;
    }
  } else {
    selftest.ready = true;
  }
  publish();
  window.addEventListener('load', publish);
})();
