// Copyright (c) 2026 The LiveMail authors; ISC licence (see LICENSE).
// The browser's part of web_player.sh: headless Chromium with WebGL by
// SwiftShader opens the message page (or, while wapd has no 3D page, a
// page of our own over the character's face.glb), opens the 3D player,
// holds five frames and compares each with `livemail render --mode 3d`.
// TAP lines continue from TAP_START; their last number goes to
// TAP_COUNT. Exit 0 when every check passed, 1 when one failed, 2 when
// the browser could not run.
import { existsSync, readFileSync, writeFileSync } from 'node:fs';
import { spawnSync } from 'node:child_process';
import { createServer } from 'node:http';
import { join } from 'node:path';
import { deflateSync, inflateSync } from 'node:zlib';

import { diag, done, launch, ok } from './chromium_lib.mjs';

const { BASE, TOKEN, CHAR, LM, SHOTS, TMPD, OWNFAP, WML } = process.env;
const SIZE = 512;
// An 8-bit RGB or RGBA PNG, not interlaced (what livemail writes), as RGBA.
function pngDecode(b) {
	let p = 8, w = 0, h = 0, ct = 0;
	const idat = [];
	while (p + 8 <= b.length) {
		const len = b.readUInt32BE(p), type = b.toString('latin1', p + 4, p + 8);
		const d = b.subarray(p + 8, p + 8 + len);
		if (type === 'IHDR') {
			w = d.readUInt32BE(0);
			h = d.readUInt32BE(4);
			ct = d[9];
			if (d[8] !== 8 || d[12] !== 0 || (ct !== 2 && ct !== 6))
				throw new Error('png: not 8-bit RGB(A), not interlaced');
		} else if (type === 'IDAT')
			idat.push(d);
		p += 12 + len;
	}
	const raw = inflateSync(Buffer.concat(idat)), bpp = ct === 6 ? 4 : 3;
	const out = Buffer.alloc(w * h * 4), stride = w * bpp;
	let prev = Buffer.alloc(stride);
	for (let y = 0; y < h; y++) {
		const f = raw[y * (stride + 1)];
		const row = Buffer.from(raw.subarray(y * (stride + 1) + 1, (y + 1) * (stride + 1)));
		for (let x = 0; x < stride; x++) {
			const a = x >= bpp ? row[x - bpp] : 0, up = prev[x];
			const c = x >= bpp ? prev[x - bpp] : 0;
			let v = row[x];
			if (f === 1) v += a;
			else if (f === 2) v += up;
			else if (f === 3) v += (a + up) >> 1;
			else if (f === 4) {
				const pp = a + up - c, pa = Math.abs(pp - a);
				const pb = Math.abs(pp - up), pc = Math.abs(pp - c);
				v += pa <= pb && pa <= pc ? a : pb <= pc ? up : c;
			}
			row[x] = v & 255;
		}
		for (let x = 0; x < w; x++) {
			for (let k = 0; k < 3; k++)
				out[(y * w + x) * 4 + k] = row[x * bpp + k];
			out[(y * w + x) * 4 + 3] = 255;
		}
		prev = row;
	}
	return { w, h, px: out };
}

function crc32(b) {
	let c = -1;
	for (let i = 0; i < b.length; i++) {
		c ^= b[i];
		for (let k = 0; k < 8; k++)
			c = c & 1 ? 0xedb88320 ^ (c >>> 1) : c >>> 1;
	}
	return (c ^ -1) >>> 0;
}

function pngEncode(w, h, rgba) {
	const chunk = (t, d) => {
		const l = Buffer.alloc(4), c = Buffer.alloc(4), td = Buffer.concat([Buffer.from(t, 'latin1'), d]);
		l.writeUInt32BE(d.length);
		c.writeUInt32BE(crc32(td));
		return Buffer.concat([l, td, c]);
	};
	const raw = Buffer.alloc(h * (w * 4 + 1));
	for (let y = 0; y < h; y++)
		rgba.copy(raw, y * (w * 4 + 1) + 1, y * w * 4, (y + 1) * w * 4);
	const ihdr = Buffer.alloc(13);
	ihdr.writeUInt32BE(w, 0);
	ihdr.writeUInt32BE(h, 4);
	ihdr[8] = 8;
	ihdr[9] = 6;
	return Buffer.concat([Buffer.from([0x89, 80, 78, 71, 13, 10, 26, 10]),
	    chunk('IHDR', ihdr), chunk('IDAT', deflateSync(raw)), chunk('IEND', Buffer.alloc(0))]);
}

// A livemail-fap(5) stream: "2.1 NAME FPS N", then per frame its 68-bit
// mask and its values (frame number, FAP 1's 4, FAP 2's 6, the rest).
function fapRead(text) {
	const t = text.split('\n').map((l) => l.replace(/#.*/, '')).join(' ').trim().split(/\s+/);
	let i = 0;
	const next = () => {
		if (i >= t.length)
			throw new Error('fap: truncated');
		return Number(t[i++]);
	};
	next();
	i++;	// the name
	const fps = next(), nf = next(), frames = [];
	for (let k = 0; k < nf; k++) {
		const set = new Uint8Array(69), value = new Int32Array(69);
		for (let f = 1; f <= 68; f++)
			set[f] = next();
		next();
		const f = { set, value, viseme: {}, expression: {} };
		if (set[1])
			f.viseme = { select1: next(), select2: next(), blend: next(), def: next() };
		if (set[2])
			f.expression = { select1: next(), intensity1: next(), select2: next(),
			    intensity2: next(), init_face: next(), def: next() };
		for (let q = 3; q <= 68; q++)
			if (set[q])
				value[q] = next();
		frames.push(f);
	}
	return { fps, frames };
}

// The inverse: frames as a livemail-fap(5) stream.
function fapWrite(frames, fps) {
	const lines = [`2.1 turned ${fps} ${frames.length}`];
	frames.forEach((f, k) => {
		const v = [k];
		lines.push(Array.from(f.set).slice(1).join(' '));
		if (f.set[1])
			v.push(f.viseme.select1, f.viseme.select2, f.viseme.blend, f.viseme.def);
		if (f.set[2])
			v.push(f.expression.select1, f.expression.intensity1, f.expression.select2,
			    f.expression.intensity2, f.expression.init_face, f.expression.def);
		for (let q = 3; q <= 68; q++)
			if (f.set[q])
				v.push(f.value[q]);
		lines.push(v.join(' '));
	});
	return lines.join('\n') + '\n';
}

// Silhouettes (not the background) and PSNR inside both, 2 px off the edge.
function compare(a, b, bg) {
	const N = SIZE * SIZE, ia = new Uint8Array(N), ib = new Uint8Array(N);
	let inter = 0, uni = 0, agree = 0;
	for (let i = 0; i < N; i++) {
		ia[i] = a[4 * i] !== bg[0] || a[4 * i + 1] !== bg[1] || a[4 * i + 2] !== bg[2] ? 1 : 0;
		ib[i] = b[4 * i] !== bg[0] || b[4 * i + 1] !== bg[1] || b[4 * i + 2] !== bg[2] ? 1 : 0;
		inter += ia[i] & ib[i];
		uni += ia[i] | ib[i];
		agree += ia[i] === ib[i] ? 1 : 0;
	}
	let se = 0, cnt = 0;
	for (let y = 2; y < SIZE - 2; y++)
		for (let x = 2; x < SIZE - 2; x++) {
			let all = 1;
			for (let dy = -2; dy <= 2 && all; dy++)
				for (let dx = -2; dx <= 2 && all; dx++) {
					const j = (y + dy) * SIZE + x + dx;
					all = ia[j] & ib[j];
				}
			if (!all)
				continue;
			const i = y * SIZE + x;
			for (let k = 0; k < 3; k++) {
				const d = a[4 * i + k] - b[4 * i + k];
				se += d * d;
			}
			cnt += 3;
		}
	const mse = cnt ? se / cnt : 0;
	return { iou: uni ? inter / uni : 1, agree: agree / N,
	    psnr: mse > 0 ? 10 * Math.log10(255 * 255 / mse) : 99, inside: cnt / 3 };
}

// Our own page while wapd serves no 3D message: face.glb and the player.
function ownServer() {
	const files = {
		'/face.glb': [join(CHAR, 'face.glb'), 'model/gltf-binary'],
		'/player.js': [join(WML, 'player.js'), 'text/javascript'],
		'/player.css': [join(WML, 'player.css'), 'text/css'],
	};
	const html = '<!DOCTYPE html><html><head><title>3D</title>' +
	    '<link rel="stylesheet" href="/player.css"></head><body>' +
	    '<div class="lm-3d" data-model="/face.glb"><button type="button" ' +
	    'class="lm-3d-open" hidden="hidden">Turn the head (3D)</button></div>' +
	    '<script src="/player.js"></script></body></html>';
	const srv = createServer((req, res) => {
		const f = files[req.url];
		if (req.url === '/') {
			res.writeHead(200, { 'Content-Type': 'text/html; charset=utf-8',
			    'Content-Security-Policy': "default-src 'self'" });
			res.end(html);
		} else if (f && existsSync(f[0])) {
			res.writeHead(200, { 'Content-Type': f[1] });
			res.end(readFileSync(f[0]));
		} else {
			res.writeHead(404);
			res.end();
		}
	});
	return new Promise((resolve) => srv.listen(0, '127.0.0.1', () => resolve(srv)));
}

const context = await launch(['--headless=new', '--use-angle=swiftshader',
	'--enable-unsafe-swiftshader', '--autoplay-policy=no-user-gesture-required'],
    { viewport: { width: 700, height: 1200 } });
const page = context.pages()[0] || await context.newPage();
page.setDefaultTimeout(20000);
const errors = [];
page.on('pageerror', (e) => errors.push(String(e)));
page.on('console', (m) => {
	if (m.type() === 'error' && !/^Failed to load resource/.test(m.text()))
		errors.push(m.text());
});
page.on('response', (r) => {
	// The browser asks for /favicon.ico on its own.
	if (r.status() >= 400 && !r.url().endsWith('/favicon.ico'))
		errors.push(`${r.status()} ${r.url()}`);
});
let srv = null;
try {
	const msgUrl = `${BASE}/m/${TOKEN}`;
	const html = await (await fetch(msgUrl)).text();
	const real = /class="lm-3d"/.test(html) && /data-fba="[^"]+"/.test(html);
	let fapFile = OWNFAP, own = null;
	if (real) {
		await page.goto(msgUrl);
		const fba = await page.getAttribute('.lm-3d', 'data-fba');
		const r = await fetch(new URL(fba, msgUrl));
		ok(r.ok && r.headers.get('content-type').startsWith('application/x-livemail-fba'),
		    `the page links the message's .fba (${r.status})`);
		fapFile = join(TMPD, 'msg.fba');
		writeFileSync(fapFile, Buffer.from(await r.arrayBuffer()));
		const video = await page.$('video.lm-video');
		ok(video !== null, 'the photo-mode video comes first on the page');
	} else {
		diag('wapd serves no 3D message page yet: our own page over face.glb, ' +
		    'frames from livemail say --out x.fap');
		own = fapRead(readFileSync(OWNFAP, 'utf8'));
		srv = await ownServer();
		await page.goto(`http://127.0.0.1:${srv.address().port}/`);
	}
	const button = page.locator('.lm-3d-open');
	await button.waitFor({ state: 'visible' });
	ok(true, 'the "Turn the head" button shows with scripts');
	await button.click();
	await page.waitForFunction(() => window.LmPlayer && LmPlayer.players.length === 1 ||
	    document.querySelector('.lm-3d[data-error]'));
	const err = await page.getAttribute('.lm-3d', 'data-error');
	ok(err === null, 'the player opens in place (WebGL)', err);
	if (own)
		await page.evaluate((f) => {
			const p = LmPlayer.players[0];
			for (const fr of f.frames) {
				fr.set = Uint8Array.from(Object.values(fr.set));
				fr.value = Int32Array.from(Object.values(fr.value));
			}
			p.frames = f.frames;
			p.fps = f.fps;
			p.play();
		}, own);
	const info = await page.evaluate(() => {
		const p = LmPlayer.players[0], m = p.model;
		let jaw = 0, jawv = -1e9, turn = 0, turnv = -1;
		for (let k = 0; k < p.frames.length; k++) {
			const e = m.effective(p.frames[k]);
			if (e[3] > jawv) { jawv = e[3]; jaw = k; }
			const t = Math.abs(e[48]) + Math.abs(e[49]);
			if (t > turnv) { turnv = t; turn = k; }
		}
		return { nf: p.frames.length, fps: p.fps, jaw, jawv, turn, turnv,
		    audio: !!p.audio, targets: m.targets.length };
	});
	ok(info.nf > 25, `${info.nf} frames at ${info.fps} fps, ${info.targets} targets`);
	if (info.audio) {
		await page.waitForFunction(() => {
			const a = LmPlayer.players[0].audio;
			return !a.paused && a.currentTime > 0.3;
		}, null, { timeout: 8000 }).catch(() => {});
		const clk = await page.evaluate(() => {
			const p = LmPlayer.players[0];
			return { k: p.now(), t: p.audio.currentTime, paused: p.audio.paused };
		});
		ok(!clk.paused && Math.abs(clk.k - Math.floor(clk.t * info.fps)) <= 1,
		    `the speech plays and the frames follow its clock (frame ${clk.k} at ${clk.t.toFixed(2)} s)`);
	} else
		diag('no speech on this page: the clock is the page\'s own');
	// Drag turns the head.
	const box = await page.locator('canvas.lm-3d-canvas').boundingBox();
	await page.mouse.move(box.x + box.width / 2, box.y + box.height / 2);
	await page.mouse.down();
	await page.mouse.move(box.x + box.width / 2 + 60, box.y + box.height / 2 + 20, { steps: 4 });
	await page.mouse.up();
	const turned = await page.evaluate(() => {
		const p = LmPlayer.players[0], r = [p.yaw, p.pitch];
		p.yaw = p.pitch = 0;
		return r;
	});
	ok(turned[0] > 0.2 && turned[1] > 0.05, `dragging turns the head (yaw ${(turned[0] * 57.3).toFixed(1)}, pitch ${(turned[1] * 57.3).toFixed(1)} degrees)`);

	const nf = info.nf, want = [info.jaw, info.turn];
	for (const f of [0.2, 0.5, 0.8, 0.35, 0.65]) {
		const k = Math.floor(nf * f);
		if (want.length < 5 && !want.includes(k))
			want.push(k);
	}
	diag(`frames ${want.join(' ')}: mouth widest at ${info.jaw} (open_jaw ${info.jawv.toFixed(0)}), ` +
	    `head most turned at ${info.turn} (${(info.turnv * 1e-5 * 57.2958).toFixed(1)} degrees)`);
	// The head turned by FAPs 48 and 49: the mouth-open frame with
	// yaw -35 -15 0 15 35 and pitch -15 15 degrees, after the message.
	const turns = [[-35, 0], [-15, 0], [0, 0], [15, 0], [35, 0], [0, -15], [0, 15]];
	const extra = await page.evaluate(([k, t]) => {
		const p = LmPlayer.players[0], f0 = p.frames[k], out = [];
		for (const [yaw, pitch] of t) {
			const f = { set: Uint8Array.from(f0.set), value: Int32Array.from(f0.value),
			    viseme: Object.assign({}, f0.viseme),
			    expression: Object.assign({}, f0.expression) };
			f.set[48] = f.set[49] = 1;
			f.value[48] = Math.round(pitch * Math.PI / 180 * 1e5);
			f.value[49] = Math.round(yaw * Math.PI / 180 * 1e5);
			out.push(f);
		}
		const n0 = p.frames.length;
		p.frames = p.frames.concat(out);
		return { n0, frames: out.map((f) => ({ set: Array.from(f.set),
		    value: Array.from(f.value), viseme: f.viseme, expression: f.expression })) };
	}, [info.jaw, turns]);
	const turnFap = join(TMPD, 'turned.fap');
	writeFileSync(turnFap, fapWrite(extra.frames, info.fps));
	const bg = [96, 96, 96];
	const checks = want.map((k) => [k, fapFile, k, `frame ${k}`]).concat(
	    turns.map((t, i) => [extra.n0 + i, turnFap, i,
	    `frame ${info.jaw} turned yaw ${t[0]} pitch ${t[1]}`]));
	for (const [k, file, ck, what] of checks) {
		const b64 = await page.evaluate((kk) => LmPlayer.players[0].hold(kk), k);
		const gl = Buffer.from(b64, 'base64');
		const out = join(TMPD, `c-${k}.png`);
		const r = spawnSync(LM, ['render', '--model', CHAR, '--mode', '3d', '--size',
		    `${SIZE}x${SIZE}`, '--fap', file, '--frame', String(ck), '--texture',
		    join(CHAR, 'face.jpg'), '--out', out], { encoding: 'utf8' });
		if (r.status !== 0) {
			ok(false, `livemail render ${what}`, r.stderr);
			continue;
		}
		const c = pngDecode(readFileSync(out));
		const m = compare(gl, c.px, bg);
		writeFileSync(join(SHOTS, `player-${k}.png`), pngEncode(SIZE, SIZE, gl));
		writeFileSync(join(SHOTS, `c-${k}.png`), readFileSync(out));
		ok(m.iou >= 0.99 && m.psnr >= 30, `${what}: silhouettes IoU ${(100 * m.iou).toFixed(2)} % ` +
		    `(agree on ${(100 * m.agree).toFixed(2)} % of pixels), PSNR ${m.psnr.toFixed(1)} dB ` +
		    `over ${m.inside} pixels`);
	}
	ok(errors.length === 0, 'no script errors on the page', errors.join('\n'));
} catch (e) {
	ok(false, `the player test ran: ${e}`, e.stack);
}
await context.close();
if (srv)
	srv.close();
done();
