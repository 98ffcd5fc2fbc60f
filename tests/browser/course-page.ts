/**
 * A course page on another origin that embeds the app in an iframe, records every message from the frame in
 * `window.received`, and can send it messages (`window.send`): the host side of the host API (docs/embedding.md),
 * shared by the host-api, auto-height and floods specs. A spec adds page-specific script (a flood) as `script`.
 */
import type { Frame, Page } from '@playwright/test'
import { test, expect } from './fixtures'
import { startStaticServer, type StaticServer } from './static-server'

export interface Received {
  type: string
  [field: string]: unknown
}

export interface CoursePage {
  /** The host page's origin (another port of 127.0.0.1 than the app's). */
  readonly origin: string
  /** Opens the course page embedding the app's `route` and waits for the frame's `ready`. */
  open(page: Page, baseURL: string, route: string): Promise<Frame>
  /** Every message the frame has posted to the course page so far. */
  received(page: Page): Promise<Received[]>
  /** Waits for the first message that matches, and returns it. */
  waitFor(page: Page, match: (message: Received) => boolean): Promise<Received>
  /** Posts `message` to the frame, to `origin` (by default '*'). */
  send(page: Page, message: unknown, origin?: string): Promise<void>
}

/** Serves the course page for this spec file (started before its tests, closed after them). */
export function useCoursePage(
  options: { width?: number; height?: number; script?: string } = {},
): CoursePage {
  const html = `<!doctype html><title>host</title>
<iframe id="lab" width="${options.width ?? 640}" height="${options.height ?? 400}"></iframe>
<script>
  window.received = []
  const lab = document.getElementById('lab')
  lab.src = decodeURIComponent(location.hash.slice(1))
  window.addEventListener('message', (e) => {
    if (e.source === lab.contentWindow && e.data && e.data.source === 'animation-lab') window.received.push(e.data)
  })
  window.send = (m, origin) => lab.contentWindow.postMessage(m, origin || '*')
  ${options.script ?? ''}
</script>`
  let host: StaticServer | null = null
  test.beforeAll(async () => {
    host = await startStaticServer(null, { '/host.html': html })
  })
  test.afterAll(async () => host?.close())
  const received = (page: Page): Promise<Received[]> =>
    page.evaluate(() => (window as unknown as { received: Received[] }).received)
  const waitFor = async (page: Page, match: (message: Received) => boolean): Promise<Received> => {
    let found: Received | undefined
    await expect
      .poll(async () => {
        found = (await received(page)).find(match)
        return Boolean(found)
      })
      .toBe(true)
    return found!
  }
  return {
    get origin() {
      return host!.origin
    },
    async open(page, baseURL, route) {
      const src = new URL(`./#/${route}`, baseURL).href
      await page.goto(`${host!.origin}/host.html#${encodeURIComponent(src)}`)
      await waitFor(page, (m) => m.type === 'ready')
      const frame = page.frames().find((f) => f !== page.mainFrame())
      if (!frame) throw new Error('the course page has no frame')
      return frame
    },
    received,
    waitFor,
    send: (page, message, origin) =>
      page.evaluate(
        ([m, o]) => (window as unknown as { send: (m: unknown, o?: string) => void }).send(m, o),
        [message, origin] as const,
      ),
  }
}
