// The reconstruction report's page logic (plain script, no build): reads the
// JSON in <script id="report-data">, fills the frames and objects tables
// (sortable by any column; frames worst first), and shows the 3D view of a
// frame's scene.glb (viewer.js) when its row is clicked. A frame's scene is
// loaded from <frame>/scene.glb.js, a script that hands the frame's name and
// its base64 glb to window.gcaspSceneLoaded: scripts load from file://,
// fetch() does not. Frames come worst QA first.
(function () {
  'use strict';
  const data = JSON.parse(document.getElementById('report-data').textContent);

  function fixed(v, digits, scale) {
    return v === null || v === undefined ? '' : (scale * v).toFixed(digits);
  }
  function cell(row, content, value) {
    const td = row.insertCell();
    if (content instanceof Node) td.appendChild(content); else td.textContent = content;
    td.dataset.sort = value === undefined || value === null ? '' : String(value);
    return td;
  }
  function thumb(src) {
    const img = document.createElement('img');
    img.src = src;
    img.loading = 'lazy';
    img.className = 'thumb';
    img.alt = src;
    img.addEventListener('click', (e) => { e.stopPropagation(); window.open(src); });
    return img;
  }

  function sortable(table) {
    table.tHead.querySelectorAll('th').forEach((th, column) => {
      th.addEventListener('click', () => {
        const ascending = th.dataset.order !== 'asc';
        table.tHead.querySelectorAll('th').forEach((h) => delete h.dataset.order);
        th.dataset.order = ascending ? 'asc' : 'desc';
        const rows = Array.from(table.tBodies[0].rows);
        rows.sort((a, b) => {
          const x = a.cells[column].dataset.sort, y = b.cells[column].dataset.sort;
          const nx = parseFloat(x), ny = parseFloat(y);
          const c = (!isNaN(nx) && !isNaN(ny)) ? nx - ny : x.localeCompare(y);
          return ascending ? c : -c;
        });
        rows.forEach((r) => table.tBodies[0].appendChild(r));
      });
    });
  }

  function fillFrames() {
    const body = document.getElementById('frames').tBodies[0];
    data.frames.forEach((f, index) => {
      const row = body.insertRow();
      row.dataset.frame = index;
      row.className = f.ok ? '' : 'failed';
      cell(row, String(f.qa_rank), f.qa_rank);
      cell(row, f.name, f.name);
      cell(row, f.ok ? thumb(f.dir + '/overlay.png') : '', '');
      cell(row, f.ok ? thumb(f.dir + '/depth_residual.png') : '', '');
      cell(row, f.ok ? String(f.num_objects) : 'failed', f.num_objects);
      cell(row, f.num_no_answer ? String(f.num_no_answer) : '', f.num_no_answer);
      cell(row, fixed(f.depth_mae_m, 1, 1000), f.depth_mae_m);
      cell(row, fixed(f.within_1cm, 0, 100), f.within_1cm);
      cell(row, fixed(f.within_2cm, 0, 100), f.within_2cm);
      cell(row, fixed(f.within_5cm, 0, 100), f.within_5cm);
      cell(row, fixed(f.silhouette_iou, 2, 1), f.silhouette_iou);
      cell(row, fixed(f.total_ms, 0, 1), f.total_ms);
      cell(row, f.error || f.problems.join('; '), f.error || '');
      row.addEventListener('click', () => select(index));
    });
  }

  function fillObjects() {
    const body = document.getElementById('objects').tBodies[0];
    data.objects.forEach((o) => {
      const row = body.insertRow();
      row.dataset.frame = o.frame_index;
      const t = o.timings_ms || {};
      cell(row, data.frames[o.frame_index].name, data.frames[o.frame_index].name);
      cell(row, o.name, o.name);
      cell(row, o.category, o.category);
      const found = o.mask_source === 'found';
      cell(row, found ? 'found ' + fixed(o.mask_score, 2, 1) : o.mask_source, found ? o.mask_score : 2);
      cell(row, fixed(o.score, 2, 1), o.score);
      cell(row, o.size_m ? o.size_m.map((v) => (100 * v).toFixed(1)).join(' × ') : '',
           o.size_m ? o.size_m[0] * o.size_m[1] * o.size_m[2] : '');
      cell(row, fixed(o.depth_mae_m, 1, 1000), o.depth_mae_m);
      cell(row, fixed(o.within_1cm, 0, 100), o.within_1cm);
      cell(row, fixed(o.within_2cm, 0, 100), o.within_2cm);
      cell(row, fixed(o.within_5cm, 0, 100), o.within_5cm);
      cell(row, fixed(o.silhouette_iou, 2, 1), o.silhouette_iou);
      const total = ['observe', 'segment', 'shape', 'pose', 'refine', 'mesh'].reduce((s, k) => s + (t[k] || 0), 0);
      cell(row, ['segment', 'shape', 'pose', 'refine', 'mesh'].map((k) => fixed(t[k], 0, 1)).join(' / '), total);
      row.addEventListener('click', () => select(o.frame_index));
    });
  }

  // The fused scenes' frames (reconstruct --fuse): the fused overlay and
  // residual, the share within 2 cm fused and the frame's own, the camera's
  // error where the path was estimated against given poses.
  function fillFused() {
    const rows = data.fused || [];
    if (!rows.length) {
      document.getElementById('fused-section').style.display = 'none';
      return;
    }
    const body = document.getElementById('fused').tBodies[0];
    rows.forEach((f) => {
      const row = body.insertRow();
      row.dataset.fused = f.frame;
      cell(row, f.scene, f.scene);
      cell(row, f.frame, f.frame);
      cell(row, thumb(f.dir + '/overlay.png'), '');
      cell(row, thumb(f.dir + '/depth_residual.png'), '');
      cell(row, fixed(f.within_2cm, 0, 100), f.within_2cm);
      cell(row, fixed(f.own_within_2cm, 0, 100), f.own_within_2cm);
      const e = f.camera_error;
      cell(row, e ? fixed(e.translation_m, 1, 1000) + ' / ' + fixed(e.rotation_deg, 2, 1) : '', e ? e.rotation_deg : '');
      cell(row, f.objects.join(', '), f.objects.length);
    });
  }

  // Pixels of the 3D view that are not its background (a check that the
  // scene was drawn; the tests read it from the page).
  function countForeground(canvas) {
    const copy = document.createElement('canvas');
    copy.width = canvas.width;
    copy.height = canvas.height;
    const context = copy.getContext('2d');
    context.drawImage(canvas, 0, 0);
    const pixels = context.getImageData(0, 0, copy.width, copy.height).data;
    let n = 0;
    for (let i = 0; i < pixels.length; i += 4) {
      n += Math.abs(pixels[i] - 0x20) + Math.abs(pixels[i + 1] - 0x24) + Math.abs(pixels[i + 2] - 0x2a) > 24;
    }
    return n;
  }

  let pending = null;
  window.gcaspSceneLoaded = function (name, glbBase64) {
    if (!pending || data.frames[pending.index].name !== name) return;
    const index = pending.index;
    const view = document.getElementById('view-canvas');
    window.GcaspViewer.show(view, glbBase64).then((n) => {
      // show() has drawn once; the drawing buffer is kept (viewer.mjs).
      view.dataset.nodes = String(n);
      view.dataset.foregroundPixels = String(countForeground(view.querySelector('canvas')));
      view.dataset.loaded = name;
    }, (e) => console.error('scene ' + name + ': ' + e));
  };

  function select(index) {
    const f = data.frames[index];
    document.querySelectorAll('tr.selected').forEach((r) => r.classList.remove('selected'));
    document.querySelectorAll('tr[data-frame="' + index + '"]').forEach((r) => r.classList.add('selected'));
    document.getElementById('view-title').textContent = f.name;
    const view = document.getElementById('view-canvas');
    if (!f.ok || !f.has_glb || !window.GcaspViewer) {
      view.textContent = f.ok ? 'no scene.glb for this frame' : 'failed: ' + f.error;
      return;
    }
    if (pending && pending.script) pending.script.remove();
    const script = document.createElement('script');
    script.src = f.dir + '/scene.glb.js';
    pending = {index, script};
    document.body.appendChild(script);
  }

  document.getElementById('summary').textContent = data.summary_line;
  fillFrames();
  fillObjects();
  fillFused();
  sortable(document.getElementById('frames'));
  sortable(document.getElementById('objects'));
  sortable(document.getElementById('fused'));
  const first = data.frames.findIndex((f) => f.ok && f.has_glb);
  if (first >= 0) select(first);
})();
