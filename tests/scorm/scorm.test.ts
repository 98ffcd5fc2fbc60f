import { describe, expect, it } from 'vitest'
import { MAX_SEED } from '../../src/app/exercise'
import { emptyWork, jsonStore, sanitizeWork, type ExerciseWork } from '../../src/app/exercise-storage'
import { call, findApi, type Scorm12Api } from '../../src/scorm/api'
import { formatAssignment, parseAssignment, seedFor, summarize } from '../../src/scorm/assignment'
import { SUSPEND_LIMIT, suspendText } from '../../src/scorm/boot'
import { scormManifest, withPackageMeta } from '../../scripts/scorm-manifest'
import { readZip, writeZip } from '../../scripts/zip'

describe('assignments', () => {
  it('parses moon:1,gimbal:2 and refuses anything else', () => {
    expect(parseAssignment('moon:1,gimbal:2, interpolation:1')).toEqual([
      { scene: 'moon', exercise: 1 },
      { scene: 'gimbal', exercise: 2 },
      { scene: 'interpolation', exercise: 1 },
    ])
    expect(formatAssignment(parseAssignment('moon:1,gimbal:2')!)).toBe('moon:1,gimbal:2')
    for (const bad of [
      '',
      'moon',
      'moon:0',
      'moon:x',
      'Moon:1',
      '../x:1',
      'moon:1,',
      Array(21).fill('moon:1').join(','),
    ])
      expect(parseAssignment(bad), bad).toBeNull()
  })

  it('gives each student a seed of their own, the same every time, in 1…MAX_SEED', () => {
    const item = { scene: 'moon', exercise: 1 }
    expect(seedFor('alice', item)).toBe(seedFor('alice', item))
    expect(seedFor('alice', item)).not.toBe(seedFor('bob', item))
    expect(seedFor('alice', item)).not.toBe(seedFor('alice', { scene: 'moon', exercise: 2 }))
    // Spread: 2000 students on one exercise share few seeds (birthday bound ~ 200 pairs of 9999).
    const seeds = new Set<number>()
    for (let i = 0; i < 2000; i++) {
      const seed = seedFor(`s${i}`, item)
      expect(seed).toBeGreaterThanOrEqual(1)
      expect(seed).toBeLessThanOrEqual(MAX_SEED)
      seeds.add(seed)
    }
    expect(seeds.size).toBeGreaterThan(1700)
  })

  it('scores the mean of each exercise’s best, incomplete until each is checked', () => {
    const work = (best: number, correct = false): ExerciseWork => ({
      ...emptyWork(),
      attempts: 1,
      best,
      correct,
    })
    expect(summarize([null, null], 80)).toEqual({ raw: 0, done: 0, solved: 0, status: 'incomplete' })
    expect(summarize([work(1, true), null], 80).status).toBe('incomplete')
    expect(summarize([work(0), work(0)], 80)).toEqual({ raw: 0, done: 2, solved: 0, status: 'failed' })
    expect(summarize([work(1, true), work(0.5)], 70)).toMatchObject({ raw: 75, status: 'passed' })
    expect(summarize([work(1, true), work(1, true)], 100)).toEqual({
      raw: 100,
      done: 2,
      solved: 2,
      status: 'passed',
    })
  })
})

describe('the SCORM API', () => {
  const api = (name: string): Scorm12Api => ({ LMSInitialize: () => name }) as unknown as Scorm12Api
  it('is found on the parent chain, then the opener’s', () => {
    const top = { API: api('top') } as unknown as Window & { parent: Window }
    top.parent = top
    const middle = { parent: top } as unknown as Window
    const self = { parent: middle, top } as unknown as Window
    expect(findApi(self)?.LMSInitialize('')).toBe('top')
    const opener = { API: api('opener') } as unknown as Window & { parent: Window }
    opener.parent = opener
    const alone = { top: { opener } } as unknown as Window & { parent: Window }
    alone.parent = alone
    ;(alone.top as unknown as { opener: Window }).opener = opener
    expect(findApi(alone)?.LMSInitialize('')).toBe('opener')
  })
  it('is not found behind a window that throws (another origin)', () => {
    const foreign = new Proxy(
      {},
      {
        get: () => {
          throw new Error('SecurityError')
        },
      },
    ) as Window
    const self = { parent: foreign, top: foreign } as unknown as Window
    expect(findApi(self)).toBeNull()
  })
  it('counts a throw or false as a failed call', () => {
    expect(call(() => 'true')).toBe('true')
    expect(call(() => 'false')).toBeNull()
    expect(call(() => false)).toBeNull()
    expect(
      call(() => {
        throw new Error('down')
      }),
    ).toBeNull()
  })
})

describe('suspend_data', () => {
  it('stays within SCORM 1.2’s 4096 characters, dropping answers first', () => {
    const records: Record<string, ExerciseWork> = {}
    for (let i = 0; i < 20; i++)
      records[`moon:1:${i + 1}`] = {
        ...emptyWork(),
        answers: { a: 'x'.repeat(40), b: 'y'.repeat(40), c: 'z'.repeat(40) },
        attempts: 3,
        best: 0.5,
      }
    const text = JSON.stringify(records)
    expect(text.length).toBeGreaterThan(SUSPEND_LIMIT)
    const compact = suspendText(text)
    expect(compact.length).toBeLessThanOrEqual(SUSPEND_LIMIT)
    expect(JSON.parse(compact)['moon:1:3']).toMatchObject({ attempts: 3, best: 0.5, answers: {} })
    expect(suspendText('{"a":1}')).toBe('{"a":1}')
  })
  it('reads back only well-formed records', () => {
    let text = JSON.stringify({
      'moon:1:7': { answers: { a: '1' }, hints: 2, attempts: 1, fields: { a: true }, best: 1, correct: true },
      '<x>': {},
      'moon:2:3': 'junk',
    })
    const store = jsonStore(
      () => text,
      (next) => (text = next),
    )
    expect(store.keys()).toEqual(['moon:1:7'])
    expect(store.load('moon:1:7')).toMatchObject({ hints: 2, correct: true })
    expect(sanitizeWork({ hints: -3, attempts: 'x', best: 7, answers: { __proto__: 'x', a: 5 } })).toEqual(
      emptyWork(),
    )
    text = 'not json'
    expect(store.load('moon:1:7')).toBeNull()
  })
})

describe('packages', () => {
  it('zips and unzips, byte for byte, with valid CRCs', () => {
    const entries = [
      { name: 'imsmanifest.xml', data: Buffer.from('<manifest/>') },
      { name: 'assets/a.js', data: Buffer.from('console.log(1);\n'.repeat(500)) },
      { name: 'empty.txt', data: Buffer.alloc(0) },
      { name: 'ünïcode.txt', data: Buffer.from([0, 1, 2, 255]) },
    ]
    const zip = writeZip(entries)
    expect(zip.readUInt32LE(0)).toBe(0x04034b50)
    const back = readZip(zip)
    expect(back.map((e) => e.name)).toEqual(entries.map((e) => e.name))
    back.forEach((e, i) => expect(e.data.equals(entries[i].data)).toBe(true))
    // The repeated text is deflated: the zip is much smaller than what it holds.
    expect(zip.length).toBeLessThan(2000)
    expect(() => writeZip([{ name: '../evil', data: Buffer.alloc(1) }])).toThrow()
  })

  it('writes a SCORM 1.2 manifest: schema 1.2, one SCO at index.html, every file, the mastery score', () => {
    const xml = scormManifest({
      id: 'moon',
      title: 'Moon & <stars>',
      mastery: 80,
      files: ['index.html', 'assets/a.js'],
    })
    expect(xml).toMatch(/^<\?xml version="1.0" encoding="UTF-8"\?>/)
    expect(xml).toContain('<schemaversion>1.2</schemaversion>')
    expect(xml).toContain('adlcp:scormtype="sco" href="index.html"')
    expect(xml).toContain('<file href="assets/a.js"/>')
    expect(xml).toContain('<adlcp:masteryscore>80</adlcp:masteryscore>')
    expect(xml).toContain('<title>Moon &amp; &lt;stars&gt;</title>')
    expect(xml.match(/identifierref="([^"]+)"/)?.[1]).toBe(xml.match(/<resource identifier="([^"]+)"/)?.[1])
    expect(() => scormManifest({ id: 'a b', title: '', mastery: 0, files: [] })).toThrow()
    // Every schema file the manifest names is one the package ships (issue 26): here, none is named.
    const named = [...xml.matchAll(/[\w.-]+\.xsd\b/g)].map((m) => m[0])
    for (const file of named) expect(['index.html', 'assets/a.js']).toContain(file)
    expect(xml).not.toContain('schemaLocation')
  })

  it('puts the assignment in a meta tag of index.html', () => {
    const html = withPackageMeta('<html><head><title>x</title></head></html>', 'moon:1,moon:2', 70)
    const content = /<meta name="animation-lab-package" content="([^"]*)">/.exec(html)?.[1] ?? ''
    const params = new URLSearchParams(content.replace(/&amp;/g, '&'))
    expect(params.get('assignment')).toBe('moon:1,moon:2')
    expect(params.get('mastery')).toBe('70')
  })
})
