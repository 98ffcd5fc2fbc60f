/**
 * A small static file server on 127.0.0.1 for the tests that need a second origin: a course
 * page that embeds the app, an LMS page that runs a SCORM package from an unzipped folder.
 */
import { createServer, type Server } from 'node:http'
import { readFile, stat } from 'node:fs/promises'
import { extname, join, normalize, sep } from 'node:path'

const TYPES: Record<string, string> = {
  '.html': 'text/html; charset=utf-8',
  '.js': 'text/javascript; charset=utf-8',
  '.css': 'text/css; charset=utf-8',
  '.json': 'application/json',
  '.svg': 'image/svg+xml',
  '.png': 'image/png',
  '.woff2': 'font/woff2',
  '.xml': 'application/xml',
  '.xsd': 'application/xml',
}

export interface StaticServer {
  /** `http://127.0.0.1:<port>` */
  origin: string
  close(): Promise<void>
}

/** Serves `root` (if given) and the fixed `pages` (path → [content type, body]) on a free port. */
export async function startStaticServer(
  root: string | null,
  pages: Record<string, string | Buffer> = {},
  headers: Record<string, string> = {},
): Promise<StaticServer> {
  const server: Server = createServer((request, response) => {
    void (async () => {
      const path = decodeURIComponent(new URL(request.url ?? '/', 'http://x').pathname)
      const page = pages[path]
      const send = (status: number, type: string, body: string | Buffer): void => {
        response.writeHead(status, { 'Content-Type': type, 'Cache-Control': 'no-store', ...headers })
        response.end(body)
      }
      if (path === '/favicon.ico') return send(204, 'image/x-icon', '')
      if (page !== undefined) return send(200, TYPES[extname(path)] ?? 'text/html; charset=utf-8', page)
      if (!root) return send(404, 'text/plain', 'not found')
      const file = normalize(join(root, path.endsWith('/') ? `${path}index.html` : path))
      if (!file.startsWith(normalize(root) + sep) && file !== normalize(root))
        return send(403, 'text/plain', 'no')
      try {
        if (!(await stat(file)).isFile()) return send(404, 'text/plain', 'not found')
        send(200, TYPES[extname(file)] ?? 'application/octet-stream', await readFile(file))
      } catch {
        send(404, 'text/plain', 'not found')
      }
    })()
  })
  await new Promise<void>((resolve) => server.listen(0, '127.0.0.1', resolve))
  const address = server.address()
  const port = typeof address === 'object' && address ? address.port : 0
  return {
    origin: `http://127.0.0.1:${port}`,
    close: () =>
      new Promise<void>((resolve) => {
        server.closeAllConnections()
        server.close(() => resolve())
      }),
  }
}
