// The camera panel: the latest JPEG frame from the stream with the detection box, the image
// centre and the horizontal error of the box centre from it; after a mission ends, the frame it
// ended on (boxed by the service) until the next mission starts.

export class CameraView {
  constructor(canvas, info) {
    this.canvas = canvas;
    this.ctx = canvas.getContext('2d');
    this.info = info;
    this.busy = false;
    this.pending = null;
    this.frames = 0;
    this.detections = 0;
    this.held = null;  // The ended mission whose final frame is shown.
    this.onBox = () => {};  // Called when a frame with a detection box is drawn.
  }

  // Shows the final frame of ended 'mission' (its result's seen.frame) and keeps it while no
  // mission runs.
  async hold(mission) {
    const url = mission.result && mission.result.seen && mission.result.seen.frame;
    if (!url || this.held === mission.id) return;
    this.held = mission.id;
    try {
      const res = await fetch(url);
      if (!res.ok) throw new Error(`HTTP ${res.status}`);
      const bitmap = await createImageBitmap(await res.blob());
      if (this.held !== mission.id) return;
      this.canvas.width = bitmap.width;
      this.canvas.height = bitmap.height;
      this.ctx.drawImage(bitmap, 0, 0);
      bitmap.close();
      this.canvas.dataset.held = String(mission.id);
      this.info.textContent = `mission #${mission.id} ended: ${mission.result.summary ?? mission.state}`;
    } catch (e) {
      this.info.textContent = `final frame unavailable: ${e.message}`;
    }
  }

  release() {
    this.held = null;
    delete this.canvas.dataset.held;
  }

  // 'frame': {"stamp","width","height","jpeg","object","detection"|null,"pixel_error_px"|null}.
  show(frame) {
    if (this.held !== null && !frame.object) return;  // Keep the final frame while idle.
    if (frame.object) this.release();
    this.pending = frame;
    if (!this.busy) this.next();
  }

  // Decodes one frame at a time; a frame that arrives meanwhile replaces the pending one.
  async next() {
    const frame = this.pending;
    this.pending = null;
    if (!frame) return;
    this.busy = true;
    try {
      const blob = new Blob([Uint8Array.from(atob(frame.jpeg), (ch) => ch.charCodeAt(0))],
                            {type: 'image/jpeg'});
      const bitmap = await createImageBitmap(blob);
      this.render(frame, bitmap);
      bitmap.close();
    } catch (e) {
      this.info.textContent = `frame could not be decoded: ${e.message}`;
    } finally {
      this.busy = false;
      if (this.pending) this.next();
    }
  }

  render(frame, bitmap) {
    const {canvas, ctx} = this;
    if (canvas.width !== bitmap.width || canvas.height !== bitmap.height) {
      canvas.width = bitmap.width;
      canvas.height = bitmap.height;
    }
    ctx.drawImage(bitmap, 0, 0);
    const sx = bitmap.width / (frame.width || bitmap.width);
    const sy = bitmap.height / (frame.height || bitmap.height);
    const cx = canvas.width / 2;
    ctx.strokeStyle = 'rgba(255, 255, 255, 0.6)';
    ctx.setLineDash([6, 6]);
    ctx.lineWidth = 1;
    ctx.beginPath();
    ctx.moveTo(cx, 0);
    ctx.lineTo(cx, canvas.height);
    ctx.stroke();
    ctx.setLineDash([]);
    const d = frame.detection;
    if (d) {
      const x0 = d.u_min * sx;
      const y0 = d.v_min * sy;
      const w = (d.u_max - d.u_min) * sx;
      const h = (d.v_max - d.v_min) * sy;
      ctx.strokeStyle = '#ffd400';
      ctx.lineWidth = 3;
      ctx.strokeRect(x0, y0, w, h);
      const bx = x0 + w / 2;
      ctx.beginPath();
      ctx.moveTo(cx, y0 + h / 2);
      ctx.lineTo(bx, y0 + h / 2);
      ctx.stroke();
    }
    this.frames += 1;
    if (d) {
      this.detections += 1;
      this.onBox(frame);
    }
    Object.assign(this.canvas.dataset, {frames: String(this.frames), detections: String(this.detections)});
    const err = frame.pixel_error_px;
    this.info.textContent = !frame.object ? 'no mission running'
      : d ? `${frame.object} detected (score ${(d.score ?? 0).toFixed(2)}), horizontal error ${err == null ? 'n/a' : `${Math.round(err)} px`}`
        : `${frame.object}: not in view`;
  }
}
