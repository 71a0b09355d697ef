// The live plots (dygraphs): bit speed, top-drive speed, torques and, for a bit that cuts
// rock, weight on bit and rate of penetration; one line per controller in its registry colour.
// Drag to zoom (every plot follows), double-click to zoom out; the legend reads the values
// under the cursor. The rig's time shows as a vertical line.
/* global Dygraph */
'use strict';
window.Plots = (function () {
  const PLOTS = [
    { id: 'bit', title: 'Bit speed ω_b', unit: 'rad/s', column: 'omega_b', reference: true },
    { id: 'top', title: 'Top-drive speed ω_r', unit: 'rad/s', column: 'omega_r', reference: true },
    { id: 'torque', title: 'Top-drive torque T_m (solid), bit friction torque T_f (dashed)', unit: 'kN m', column: 'T_m', second: 'T_f', scale: 1e-3 },
    { id: 'wob', title: 'Weight on bit W_b', unit: 'kN', column: 'W_b', scale: 1e-3, drilling: true },
    { id: 'rop', title: 'Rate of penetration', unit: 'm/h', column: 'V_b', scale: 3600, drilling: true },
  ];
  let graphs = [];
  let cursorTime = null;
  let sync = null;

  function series(runs, plot, width) {
    const labels = ['t'];
    const colors = [];
    const patterns = {};
    const cols = [];
    runs.forEach((run) => {
      labels.push(run.display); colors.push(run.color); cols.push([run.columns[plot.column], plot.scale || 1]);
      if (plot.second) {
        const name = run.display + ' ' + plot.second;
        labels.push(name); colors.push(run.color); cols.push([run.columns[plot.second], plot.scale || 1]);
        patterns[name] = { strokePattern: [6, 4] };
      }
    });
    if (plot.reference && runs.length && runs[0].columns.omega_ref) {
      labels.push('reference'); colors.push('#5b6770'); cols.push([runs[0].columns.omega_ref, 1]);
      patterns.reference = { strokePattern: [2, 3] };
    }
    const t = runs[0].columns.t_s;
    const rows = [];
    for (const i of kept(cols.map((c) => c[0]), t.length, width)) {
      const row = new Array(cols.length + 1);
      row[0] = t[i];
      for (let c = 0; c < cols.length; ++c) row[c + 1] = cols[c][0][i] * cols[c][1];
      rows.push(row);
    }
    return { rows, labels, colors, patterns };
  }

  // The samples drawn: all of them up to about two per pixel; beyond, in each bucket of
  // samples, those where any series has its minimum or maximum (every peak and trough stays).
  // dygraphs draws 1500 rows several times quicker than 6000.
  function kept(series, n, width) {
    const target = Math.max(400, 2 * width);
    if (n <= target) return Array.from({ length: n }, (_, i) => i);
    const bucket = Math.max(2, Math.ceil(n * 2 * series.length / target));
    const out = [0];
    for (let start = 1; start < n - 1; start += bucket) {
      const end = Math.min(n - 1, start + bucket);
      const picks = new Set();
      for (const y of series) {
        let lo = start, hi = start;
        for (let i = start + 1; i < end; ++i) { if (y[i] < y[lo]) lo = i; if (y[i] > y[hi]) hi = i; }
        picks.add(lo); picks.add(hi);
      }
      out.push(...Array.from(picks).sort((a, b) => a - b));
    }
    out.push(n - 1);
    return out;
  }

  function underlay(canvas, area, g) {
    if (cursorTime === null) return;
    const x = g.toDomXCoord(cursorTime);
    canvas.fillStyle = 'rgba(31,45,61,0.55)';
    canvas.fillRect(x - 0.5, area.y, 1.5, area.h);
  }

  // Draws `runs` ({display, color, columns: {t_s, omega_b, ...}}) into `container`.
  function draw(container, runs) {
    const drilling = runs.length && runs[0].columns.W_b !== undefined;
    const wanted = PLOTS.filter((p) => !p.drilling || drilling);
    const keep = graphs.length === wanted.length && graphs.every((g, i) => g.plot.id === wanted[i].id);
    if (!keep) {
      if (sync) sync.detach();
      sync = null;
      graphs.forEach((g) => g.graph.destroy());
      graphs = [];
      container.innerHTML = '';
    }
    wanted.forEach((plot, i) => {
      const s = series(runs, plot, container.clientWidth || 800);
      const options = {
        file: s.rows, labels: s.labels, colors: s.colors, series: s.patterns,
        ylabel: plot.unit, xlabel: i === wanted.length - 1 ? 't (s)' : '',
        legend: 'always', labelsSeparateLines: false, strokeWidth: 1.6, animatedZooms: false,
        axes: { y: { axisLabelWidth: 44 } }, underlayCallback: underlay,
        valueFormatter: (v) => Number(v.toPrecision(5)).toString(),
      };
      if (keep) {
        options.labelsDiv = graphs[i].legend;
        graphs[i].graph.updateOptions(options);
        return;
      }
      const box = document.createElement('div');
      box.className = 'plot';
      box.dataset.plot = plot.id;
      const title = document.createElement('div');
      title.className = 'title';
      title.textContent = plot.title;
      box.appendChild(title);
      const legend = document.createElement('div');
      legend.className = 'legend';
      const div = document.createElement('div');
      div.className = 'graph';
      box.appendChild(legend);
      box.appendChild(div);
      container.appendChild(box);
      options.labelsDiv = legend;
      graphs.push({ plot, graph: new Dygraph(div, s.rows, options), legend });
    });
    if (!keep && graphs.length > 1 && Dygraph.synchronize) sync = Dygraph.synchronize(graphs.map((g) => g.graph), { range: false, selection: true, zoom: true });
  }

  // `redraw` false: the time is noted for the next draw only.
  function setTime(t, redraw = true) {
    cursorTime = t;
    if (!redraw) return;
    // Only the underlay moves: no data is redrawn.
    graphs.forEach((g) => g.graph.updateOptions({}, false));
  }

  return { draw, setTime };
})();
