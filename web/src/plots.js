// plots.js - the answer's figures with uPlot: the speed trace, engine torque, speed and power
// over time (paper Figs 2-3, cursors in step), break-even gain against power (Fig. 5) and
// over time. Every chart follows its box's width.
import uPlot from 'uplot';

// The paper's Fig. 5 colours for 1, 5 and 30 l/min (blue, red, yellow), then more.
const FLOW_COLORS = ['#1f6fd1', '#d62728', '#e0a800', '#2ca02c', '#9467bd', '#8c564b'];
const REF_COLOR = '#d62728';

const charts = [];
const fmt = (digits) => (u, v) => (v == null ? '–' : Number(v.toPrecision(digits)).toString());

function height(box) {
  return box.dataset.tall ? Math.min(360, Math.max(240, box.clientWidth * 0.5)) : 200;
}

function make(id, opts, data) {
  const box = document.getElementById(id);
  box.replaceChildren();
  const scales = { x: { time: false }, ...opts.scales }; // seconds and kW, not dates
  const u = new uPlot({ width: box.clientWidth || 600, height: height(box), ...opts, scales }, data, box);
  // uPlot paints the axes on the canvas: their titles are also said in words
  box.setAttribute('role', 'img');
  box.setAttribute('aria-label', opts.axes.map((a) => a.label).join('; '));
  charts.push({ u, box });
  return u;
}

export function destroyAll() {
  for (const { u } of charts) u.destroy();
  charts.length = 0;
}

let resizeQueued = false;
const observer = new ResizeObserver(() => {
  if (resizeQueued) return;
  resizeQueued = true;
  requestAnimationFrame(() => {
    resizeQueued = false;
    for (const { u, box } of charts) {
      const width = box.clientWidth;
      if (width && width !== u.width) u.setSize({ width, height: height(box) });
    }
  });
});

const timeAxis = { label: 'time (s)', stroke: '#333', grid: { stroke: '#eee' } };
const yAxis = (label, extra = {}) => ({ label, stroke: '#333', grid: { stroke: '#eee' }, size: 56, ...extra });
const timeSeries = { label: 'time', value: (u, v) => (v == null ? '–' : `${v} s`) };
const cursor = { sync: { key: 'cycle' }, drag: { x: true, y: false } };

function line(label, unit, stroke, extra = {}) {
  return { label: `${label} (${unit})`, stroke, width: 1.5, value: fmt(4), ...extra };
}

// A log axis needs positive values: with any value <= 0 the axis stays linear.
function gainScale(arrays) {
  const positive = arrays.every((a) => a.every((v) => v == null || v > 0));
  return positive ? { distr: 3 } : {};
}

// The vertical line at the cycle's maximum power on Fig. 5.
function vline(x, color) {
  return (u) => {
    const px = u.valToPos(x, 'x', true);
    if (!(px >= u.bbox.left && px <= u.bbox.left + u.bbox.width)) return;
    const ctx = u.ctx;
    ctx.save();
    ctx.strokeStyle = color;
    ctx.setLineDash([]); // not the dash of the last series drawn
    ctx.lineWidth = 2 * devicePixelRatio;
    ctx.beginPath();
    ctx.moveTo(px, u.bbox.top);
    ctx.lineTo(px, u.bbox.top + u.bbox.height);
    ctx.stroke();
    ctx.restore();
  };
}

export function drawAll(answer) {
  destroyAll();
  const ts = answer.time_series;
  const be = answer.break_even;
  const flows = be.curves.map((c) => c.flow_lpm);
  const ref = answer.inputs.reference_gain_pct;
  const t = ts.t_s;

  make('c-speed', {
    cursor,
    series: [timeSeries,
      line('reference', 'km/h', '#888', { dash: [6, 4] }),
      line('driven', 'km/h', '#1f6fd1'),
      { label: 'gear', stroke: '#2ca02c', width: 1, scale: 'gear', paths: uPlot.paths.stepped({ align: 1 }),
        value: (u, v) => (v == null ? '–' : String(v)) }],
    axes: [timeAxis, yAxis('speed (km/h)'),
      yAxis('gear', { scale: 'gear', side: 1, grid: { show: false }, size: 40, incrs: [1] })],
    scales: { gear: { range: [0, Math.max(6, ...ts.gear) + 1] } },
  }, [t, ts.v_ref_kmh, ts.v_kmh, ts.gear]);

  make('c-torque', {
    cursor,
    series: [timeSeries, line('engine torque', 'N·m', '#1f6fd1')],
    axes: [timeAxis, yAxis('torque (N·m)')],
  }, [t, ts.engine_torque_nm]);

  make('c-rpm', {
    cursor,
    series: [timeSeries, line('engine speed', 'rpm', '#1f6fd1')],
    axes: [timeAxis, yAxis('engine speed (rpm)')],
  }, [t, ts.engine_speed_rpm]);

  make('c-power', {
    cursor,
    series: [timeSeries, line('engine power', 'kW', '#1f6fd1')],
    axes: [timeAxis, yAxis('power (kW)')],
  }, [t, ts.engine_power_kw]);

  const p = be.curves[0].power_kw;
  const curves = be.curves.map((c) => c.breakeven_gain_pct);
  document.getElementById('maxp').textContent = `${be.max_power_kw.toFixed(1)} kW`;
  make('c-fig5', {
    series: [{ label: 'power', value: (u, v) => (v == null ? '–' : `${v} kW`) },
      ...flows.map((f, i) => line(`${f} l/min`, '%', FLOW_COLORS[i % FLOW_COLORS.length])),
      line('reference gain', '%', REF_COLOR, { dash: [8, 5], width: 1.5 })],
    axes: [{ ...timeAxis, label: 'engine power P_U (kW)' }, yAxis('break-even BTE gain (%)')],
    // room right of the maximum-power line, as in the paper's figure
    scales: { x: { time: false, range: [0, Math.ceil((be.max_power_kw * 1.15) / 5) * 5] }, y: gainScale(curves) },
    hooks: { draw: [vline(be.max_power_kw, '#000')] },
  }, [p, ...curves, p.map(() => ref)]);

  const gains = ts.breakeven_gain_pct;
  make('c-gain', {
    cursor,
    series: [timeSeries,
      ...flows.map((f, i) => line(`${f} l/min`, '%', FLOW_COLORS[i % FLOW_COLORS.length], { spanGaps: false })),
      line('reference gain', '%', REF_COLOR, { dash: [8, 5] })],
    axes: [timeAxis, yAxis('break-even gain (%)')],
    scales: { y: gainScale(gains) },
  }, [t, ...gains, t.map(() => ref)]);

  for (const { box } of charts) observer.observe(box);
}
