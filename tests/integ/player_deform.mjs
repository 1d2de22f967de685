// Copyright (c) 2026 The LiveMail authors; ISC licence (see LICENSE).
// node player_deform.mjs FACE.glb FILE.fap DUMP: wml/player.js's
// Model.deform() for every frame of FILE.fap, against DUMP, the C
// player's positions (deform_dump). Prints "max D mean M frames N
// vertices V" (pixels); exit 0 when the largest difference is below
// 0.1 pixel, 1 otherwise, 2 on an error.
import { readFileSync } from 'node:fs';
import { createRequire } from 'node:module';
import { fileURLToPath } from 'node:url';

const require = createRequire(import.meta.url);
const wml = process.env.WML || fileURLToPath(new URL('../../wml', import.meta.url));
const { LmPlayer } = require(`${wml}/player.js`);

// livemail-fap(5), as web_player.mjs reads it.
function fapRead(text) {
	const t = text.split('\n').map((l) => l.replace(/#.*/, '')).join(' ').trim().split(/\s+/);
	let i = 0;
	const next = () => {
		if (i >= t.length)
			throw new Error('fap: truncated');
		return Number(t[i++]);
	};
	next();
	i++;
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

try {
	const glb = readFileSync(process.argv[2]);
	const m = new LmPlayer.Model(glb.buffer.slice(glb.byteOffset, glb.byteOffset + glb.length));
	const { frames } = fapRead(readFileSync(process.argv[3], 'utf8'));
	const d = readFileSync(process.argv[4]);
	const c = new Float32Array(d.buffer.slice(d.byteOffset, d.byteOffset + d.length));
	if (c.length !== frames.length * m.n * 3)
		throw new Error(`dump has ${c.length} floats, want ${frames.length * m.n * 3}`);
	const p = new Float32Array(m.n * 3);
	let max = 0, sum = 0;
	frames.forEach((f, k) => {
		m.deform(f, p);
		for (let i = 0; i < m.n; i++) {
			const o = (k * m.n + i) * 3;
			const e = Math.hypot(p[3 * i] - c[o], p[3 * i + 1] - c[o + 1], p[3 * i + 2] - c[o + 2]);
			max = Math.max(max, e);
			sum += e;
		}
	});
	console.log(`max ${max.toFixed(4)} mean ${(sum / (frames.length * m.n)).toFixed(4)} ` +
	    `frames ${frames.length} vertices ${m.n}`);
	process.exit(max < 0.1 ? 0 : 1);
} catch (e) {
	console.log(`error ${e.message}`);
	process.exit(2);
}
