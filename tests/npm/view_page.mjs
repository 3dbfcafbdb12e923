// Opens swoop's built-in live-view page in Debian's Chromium, headless, through
// playwright-core; waits until the page shows a frame and a target; saves a
// screenshot; prints what the page shows. Usage: node view_page.mjs URL SCREENSHOT
// Exits 1 (with the page's text on stderr) when the page shows no target in 30 s.

import { chromium } from "playwright-core";

const [url, screenshot] = process.argv.slice(2);
const browser = await chromium.launch({ executablePath: process.env.CHROMIUM ?? "/usr/bin/chromium",
                                        args: ["--no-sandbox"], headless: true });
const page = await browser.newPage({ viewport: { width: 1280, height: 760 } });
const errors = [];
page.on("pageerror", (error) => errors.push(error.message));
try {
  await page.goto(url);
  await page.waitForFunction(() => document.getElementById("target-x") &&
                             document.getElementById("overlay").naturalWidth > 0, null, { timeout: 30000 });
  // The picture's frame, named by its stamp: the same as the text's once both of one frame have come.
  const captioned = await page.waitForFunction(() => {
    const picture = document.getElementById("overlay-frame").innerText;
    return picture !== "-" && picture === document.getElementById("frame").innerText;
  }, null, { timeout: 10000 }).then(() => true, () => false);
  await page.screenshot({ path: screenshot });
  // One read of the whole page: a status arriving between reads would mix two frames.
  const shown = await page.evaluate(() => {
    const text = (id) => document.getElementById(id).innerText;
    const image = document.getElementById("overlay");
    return { connection: text("connection"), frame: Number(text("frame")), picture_frame: text("overlay-frame"),
             target: [Number(text("target-x")), Number(text("target-y")), Number(text("target-z"))],
             image: [image.naturalWidth, image.naturalHeight] };
  });
  console.log(JSON.stringify({
    ...shown,
    captioned,
    errors,
  }));
} catch (error) {
  console.error(`view_page: ${error.message}\n${await page.locator("body").innerText().catch(() => "")}`);
  await page.screenshot({ path: screenshot }).catch(() => {});
  process.exitCode = 1;
} finally {
  await browser.close();
}
