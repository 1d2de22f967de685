// Copyright (c) 2026 The LiveMail authors; ISC licence (see LICENSE).
// The browser's part of web_chromium.sh: headless Chromium, driven by
// playwright-core, goes through livemail-wapd at BASE as a person would
// and prints TAP lines (the shell script adds its own and the plan; the
// number of lines printed goes to the file TAP_COUNT). Screenshots go to
// SHOTS. Exit 0 when every check passed, 1 when one failed, 2 when the
// browser could not run at all.
import { execFileSync } from 'node:child_process';
import { join } from 'node:path';

import { diag, done, launch, ok } from './chromium_lib.mjs';

const BASE = process.env.BASE;
const SHOTS = process.env.SHOTS;
const PHOTO = process.env.PHOTO;
const TOKEN = '[a-z2-7]{26}';

// FDP X Y lines of a livemail-mask(5) text.
function maskPoints(text) {
	const pts = {};
	for (const line of text.split('\n')) {
		const f = line.replace(/#.*/, '').trim().split(/\s+/);
		if (f.length === 3)
			pts[f[0]] = [Number(f[1]), Number(f[2])];
	}
	return pts;
}

// The frames of a GIF (GIF89a: image descriptors counted block by block).
function gifFrames(b) {
	if (b.length < 13 || b.toString('latin1', 0, 3) !== 'GIF')
		return -1;
	let i = 13, frames = 0;
	if (b[10] & 0x80)
		i += 3 * (1 << ((b[10] & 7) + 1));
	const skipSubBlocks = () => {
		while (i < b.length && b[i] !== 0)
			i += b[i] + 1;
		i++;
	};
	while (i < b.length) {
		const c = b[i++];
		if (c === 0x3b)
			return frames;
		if (c === 0x21) {
			i++;
			skipSubBlocks();
		} else if (c === 0x2c) {
			frames++;
			const flags = b[i + 8];
			i += 9;
			if (flags & 0x80)
				i += 3 * (1 << ((flags & 7) + 1));
			i++;		// LZW minimum code size
			skipSubBlocks();
		} else
			return -1;
	}
	return -1;
}

const context = await launch(['--headless', '--disable-gpu'],
    { viewport: { width: 900, height: 1000 } });
ok(true, `Chromium ${context.browser() ? context.browser().version() : ''} starts headless`);
const page = context.pages()[0] || await context.newPage();
page.setDefaultTimeout(15000);
const consoleErrors = [];
page.on('pageerror', (e) => consoleErrors.push(String(e)));
// What the pages' Content-Security-Policy blocks, as Chromium reports it.
const cspBlocked = [];
page.on('console', (m) => {
	if (/Content Security Policy/i.test(m.text()))
		cspBlocked.push(m.text());
});
const failures = [];
page.on('response', (r) => {
	// The browser asks for /favicon.ico on its own; wapd has none.
	if (r.status() >= 400 && !r.url().endsWith('/favicon.ico'))
		failures.push(`${r.status()} ${r.url()}`);
});
const waits = [];
page.on('request', (r) => {
	if (/\/wait\?/.test(r.url()))
		waits.push(r.url());
});
const offsite = [];
page.on('request', (r) => {
	if (!r.url().startsWith(BASE) && !r.url().startsWith('data:'))
		offsite.push(r.url());
});

try {
	// Sign up with an e-mail address and a password.
	await page.goto(`${BASE}/signup`);
	const su = page.locator('form', { has: page.locator('input[name=email]') });
	await su.locator('input[name=email]').fill('eileen@example.org');
	await su.locator('input[name=password]').fill('correct horse battery');
	await su.locator('button').click();
	await page.waitForSelector('text=Follow the link');
	ok(true, 'signed up: the address is to be proved first');
	// No mail relay here: the operator proves it (livemail(1)).
	execFileSync(`${process.env.top_builddir}/livemail`, ['-D', process.env.DATA,
	    'user', 'verify', '--email', 'eileen@example.org']);
	await page.goto(`${BASE}/signin`);
	const si = page.locator('form', { has: page.locator('input[name=email]') });
	await si.locator('input[name=email]').fill('eileen@example.org');
	await si.locator('input[name=password]').fill('correct horse battery');
	await Promise.all([page.waitForURL(`${BASE}/`), si.locator('button').click()]);
	ok((await page.textContent('body')).includes('eileen@example.org'),
	    'proved and signed in: the home page names her');

	// Upload a photo.
	await page.click('text=New character from a photo');
	await page.waitForURL(`${BASE}/create`);
	await page.fill('input[name=name]', 'Eileen');
	await page.setInputFiles('input[name=photo]', PHOTO);
	// The first photo of a wapd loads the 95 MB landmark model (issue 17):
	// about 1.5 s, more than 15 s on a loaded machine.
	await Promise.all([page.waitForURL(new RegExp(`/create/${TOKEN}$`),
	    { timeout: 60000 }), page.click('button:has-text("Upload")')]);
	const draft = page.url().split('/').pop();
	ok(true, 'the photo is uploaded: on to the mask editor');
	await page.waitForSelector('#lm-mask[data-ready="1"]');
	const photoOk = await page.evaluate(async () => {
		const href = document.querySelector('#lm-mask image').getAttribute('href');
		const r = await fetch(href);
		const b = await createImageBitmap(await r.blob());
		return [r.status, b.width, b.height];
	});
	ok(photoOk[0] === 200 && photoOk[1] === 256 && photoOk[2] === 256,
	    `the editor's photo loads (${photoOk})`);
	const handles = await page.locator('#lm-mask g.lm-pt').count();
	const labels = await page.locator('#lm-mask g.lm-pt text').allTextContents();
	ok(handles === 26 && labels.includes('2.1') && labels.includes('11.4'),
	    `26 draggable handles, each labelled (${labels.length} labels)`);

	// Drag the chin (2.1) down.
	const before = maskPoints(await page.inputValue('#lm-mask-text'));
	const chin = page.locator('#lm-mask g[data-fdp="2.1"] circle');
	await chin.scrollIntoViewIfNeeded();
	const box = await chin.boundingBox();
	const scale = await page.evaluate(() =>
	    document.getElementById('lm-mask').getScreenCTM().d);
	const cx = box.x + box.width / 2, cy = box.y + box.height / 2;
	const dy = 15;
	await page.mouse.move(cx, cy);
	await page.mouse.down();
	await page.mouse.move(cx, cy + dy / 2, { steps: 4 });
	await page.mouse.move(cx, cy + dy, { steps: 4 });
	await page.mouse.up();
	const after = maskPoints(await page.inputValue('#lm-mask-text'));
	const want = before['2.1'][1] + dy / scale;
	ok(Math.abs(after['2.1'][1] - want) < 0.3 &&
	    Math.abs(after['2.1'][0] - before['2.1'][0]) < 0.3,
	    `dragging 2.1 by ${dy} px moves it ${(after['2.1'][1] - before['2.1'][1]).toFixed(2)} ` +
	    `photo px down (want ${(dy / scale).toFixed(2)} at ${scale.toFixed(2)} px/px)`);
	const others = Object.keys(before).filter((k) => k !== '2.1' &&
	    (after[k][0] !== before[k][0] || after[k][1] !== before[k][1]));
	ok(Object.keys(after).length === 26 && others.length === 0,
	    'the other 25 points stay where they were', others.join(' '));
	const status = await page.textContent('#lm-mask-status');
	ok(status.includes('2.1 bottom of the chin'), `the status names the point: "${status}"`);
	await page.locator('#lm-mask').screenshot({ path: join(SHOTS, 'editor-svg.png') });
	await page.screenshot({ path: join(SHOTS, 'editor.png'), fullPage: true });

	// Make the character: the posted mask is the dragged one.
	const posted = page.waitForRequest((r) => r.method() === 'POST' &&
	    r.url() === `${BASE}/create/${draft}`);
	await Promise.all([page.waitForURL(new RegExp('/compose\\?c=\\d+$'), { timeout: 20000 }),
	    page.click('button:has-text("Make the character")')]);
	const form = new URLSearchParams((await posted).postData() || '');
	const sent = maskPoints(form.get('mask') || '');
	ok(form.get('csrf') && /^[a-z2-7]{26}$/.test(form.get('csrf')) &&
	    Object.keys(sent).length === 26 &&
	    Math.abs(sent['2.1'][1] - after['2.1'][1]) < 0.01 &&
	    Math.abs(sent['2.1'][1] - before['2.1'][1]) > 1,
	    `the posted mask has 2.1 at y=${sent['2.1'] && sent['2.1'][1]} ` +
	    `(was ${before['2.1'][1]}), with the form token`);
	ok((await page.textContent('main')).includes('Eileen'),
	    'the character is made: compose with Eileen');

	// Preview first: rendered, shown to its sender, not sent.
	await page.fill('input[name=to]', '+385911234567');
	await page.fill('textarea[name=text]', 'Hello, this is Eileen.');
	await page.selectOption('select[name=voice]', 'en+f3');
	await Promise.all([page.waitForURL(new RegExp(`/p/${TOKEN}$`)),
	    page.click('button:has-text("Preview")')]);
	const ptok = page.url().split('/').pop();
	await page.waitForURL(`${BASE}/m/${ptok}`, { timeout: 25000 });
	const pv = await page.evaluate(() => ({
		title: document.title,
		note: (document.querySelector('.lm-preview-note') || {}).textContent || '',
		send: !!document.querySelector('form.lm-preview-send button'),
		edit: [...document.querySelectorAll('a')].some((a) =>
		    a.textContent === 'Edit'),
		dlv: document.querySelectorAll('.lm-delivery').length,
	}));
	ok(pv.title === 'Preview' && pv.note.includes('Not sent yet') &&
	    pv.note.includes('+385911234567') &&
	    pv.note.includes('English (UK), female') && pv.send && pv.edit &&
	    pv.dlv === 0, `the preview page: Send and Edit, no delivery ("${pv.note}")`);
	await checkMessageVideo(page, ptok);
	await page.screenshot({ path: join(SHOTS, 'preview.png'), fullPage: true });
	// Edit: back to compose with the text, voice and recipient filled in.
	await Promise.all([page.waitForURL(`${BASE}/m/${ptok}/edit`),
	    page.click('a:has-text("Edit")')]);
	const ed = await page.evaluate(() => ({
		to: document.querySelector('input[name=to]').value,
		text: document.querySelector('textarea[name=text]').value.trim(),
		voice: document.querySelector('select[name=voice]').value,
	}));
	ok(ed.to === '+385911234567' && ed.text === 'Hello, this is Eileen.' &&
	    ed.voice === 'en+f3', `Edit fills compose in again (${JSON.stringify(ed)})`);

	// Compose and send.
	await page.fill('input[name=to]', '+385911234567');
	await page.fill('textarea[name=text]', 'Hello, this is Eileen.');
	const t0 = Date.now();
	await Promise.all([page.waitForURL(new RegExp(`/p/${TOKEN}$`)),
	    page.click('button:has-text("Send")')]);
	const tok = page.url().split('/').pop();
	ok(true, 'sent: the progress page');
	// progress.js goes on to the message when renderd is done.
	await page.waitForURL(`${BASE}/m/${tok}`, { timeout: 25000 });
	const secs = (Date.now() - t0) / 1000;
	ok(waits.some((u) => u.includes(`/p/${tok}/wait?`)),
	    `the progress page long-polled (${waits.length} waits) and went on ` +
	    `to the message in ${secs.toFixed(1)} s`);

	// The finished message is shown and plays with its sound: the MP4
	// with the GIF as its poster and inside it; the GIF alone without.
	const hasVideo = await page.evaluate(() =>
	    document.querySelector('figure video') !== null);
	if (hasVideo)
		await checkMessageVideo(page, tok);
	else
		await checkMessageImg(page, tok);
	const gif = await context.request.get(`${BASE}/m/${tok}.gif`);
	const body = await gif.body();
	const frames = gifFrames(body);
	ok(gif.status() === 200 && gif.headers()['content-type'] === 'image/gif' &&
	    frames > 1, `the GIF has ${frames} frames (${body.length} bytes)`);
	await page.screenshot({ path: join(SHOTS, 'message.png'), fullPage: true });
	ok(offsite.length === 0, 'nothing was fetched from anywhere but wapd', offsite.join('\n'));
	ok(consoleErrors.length === 0, 'no script errors', consoleErrors.join('\n'));
	ok(cspBlocked.length === 0, 'the pages\' CSP blocked nothing they use',
	    cspBlocked.join('\n'));
	ok(failures.length === 0, 'every request the pages made succeeded',
	    failures.join('\n'));
} catch (e) {
	ok(false, `the walk through went on to its end`, `${e.stack || e}\nat ${page.url()}`);
	try {
		await page.screenshot({ path: join(SHOTS, 'failure.png'), fullPage: true });
		diag(`screenshot of the failure in ${join(SHOTS, 'failure.png')}`);
	} catch {
		// nothing more to show
	}
}
await context.close();
done();

// The message's <video>: the MP4 with its sound (not muted), the GIF its
// poster and inside it; a click plays it (a gesture, as browsers want for
// sound), its time goes on and its audio is decoded.
async function checkMessageVideo(page, tok) {
	const v = await page.evaluate(() => {
		const e = document.querySelector('figure video');
		return { src: e.currentSrc || e.src, muted: e.muted,
		    poster: e.poster, controls: e.controls,
		    gif: e.querySelector('img') ? e.querySelector('img').src : '' };
	});
	ok(v.src === `${BASE}/m/${tok}.mp4` && !v.muted && v.controls &&
	    v.poster === `${BASE}/m/${tok}.gif` &&
	    v.gif === `${BASE}/m/${tok}.gif`,
	    `the <video> is the message's MP4 with sound, controls, the GIF its ` +
	    `poster and inside it (${v.src}, poster ${v.poster})`);
	await page.click('figure video');
	await page.evaluate(() => {
		const e = document.querySelector('figure video');
		if (e.paused)
			return e.play();
		return null;
	});
	let t0 = -1, t1 = -1, d = 0;
	try {
		await page.waitForFunction(() => {
			const e = document.querySelector('figure video');
			return e && e.readyState >= 2 && e.currentTime > 0;
		}, null, { timeout: 10000 });
		t0 = await page.evaluate(() =>
		    document.querySelector('figure video').currentTime);
		await page.waitForTimeout(400);
		[t1, d] = await page.evaluate(() => {
			const e = document.querySelector('figure video');
			return [e.currentTime, e.duration];
		});
	} catch (e) {
		diag(`the video did not start: ${e.message}`);
	}
	// It loops: a time that went back went round past its end (d s).
	const on = t1 > t0 ? t1 - t0 : t1 < t0 ? t1 + d - t0 : 0;
	ok(t0 >= 0 && t1 >= 0 && d > 0 && on > 0.05,
	    `the video plays: ${t0.toFixed(2)} s then ${t1.toFixed(2)} s of ${d.toFixed(2)} s`);
	const audio = await page.evaluate(() => {
		const e = document.querySelector('figure video');
		return { muted: e.muted, bytes: e.webkitAudioDecodedByteCount };
	});
	ok(!audio.muted && audio.bytes > 0,
	    `it plays with its sound (${audio.bytes} bytes of audio decoded)`);
}

// The message's <img>: the GIF, loaded, and what the page shows changes
// while we look (a canvas would only ever get the first frame).
async function checkMessageImg(page, tok) {
	await page.waitForFunction(() => {
		const i = document.querySelector('figure img');
		return i && i.complete && i.naturalWidth > 0;
	});
	const img = await page.evaluate(() => {
		const i = document.querySelector('figure img');
		return { src: i.src, w: i.naturalWidth, h: i.naturalHeight };
	});
	ok(img.src === `${BASE}/m/${tok}.gif` && img.w > 0,
	    `the <img> is the message's GIF and loaded (${img.w}x${img.h})`);
	const seen = new Set();
	const el = page.locator('figure img');
	for (let k = 0; k < 10; k++) {
		seen.add((await el.screenshot()).toString('base64'));
		await page.waitForTimeout(120);
	}
	ok(seen.size > 1, `the GIF plays: ${seen.size} different pictures in 10 looks`);
}
