import { describe, expect, it } from 'vitest'
import { embedAddress, iframeCode, parseSize, shareLink } from '../../src/app/share-dialog'

describe('share addresses', () => {
  const address = 'https://lab.example.edu/al/?origin=https%3A%2F%2Flms.edu#/moon?step=5&lang=en&embed=1'
  it('the link drops embed=1 and origin=', () => {
    expect(shareLink(address)).toBe('https://lab.example.edu/al/#/moon?step=5&lang=en')
  })
  it('the iframe address sets embed=1 and the language', () => {
    expect(embedAddress(shareLink(address), 'pl')).toBe(
      'https://lab.example.edu/al/#/moon?step=5&lang=pl&embed=1',
    )
  })
  it('the iframe code escapes the address', () => {
    expect(iframeCode('https://a.edu/#/x?a=1&b="2"', 640, 400, 'Lab <x>')).toBe(
      '<iframe src="https://a.edu/#/x?a=1&amp;b=&quot;2&quot;" width="640" height="400" title="Lab &lt;x&gt;" allow="fullscreen" style="border:0"></iframe>',
    )
  })
  it('a custom size is whole pixels from 360×300 to 3840×2160', () => {
    expect(parseSize('800', '500')).toEqual({ width: 800, height: 500 })
    for (const [w, h] of [
      ['359', '500'],
      ['800', '299'],
      ['8000', '500'],
      ['80.5', '500'],
      ['', '500'],
      ['x', '1'],
    ])
      expect(parseSize(w, h)).toBeNull()
  })
})
