/** subset-font (build time only, build/katex-font-subset.ts): HarfBuzz's hb-subset through its wasm build. */
declare module 'subset-font' {
  export default function subsetFont(
    font: Buffer,
    text: string,
    options?: {
      targetFormat?: 'sfnt' | 'woff' | 'woff2' | 'truetype'
      /** Drops the TrueType instructions (hb-subset's HB_SUBSET_FLAGS_NO_HINTING). */
      noHinting?: boolean
    },
  ): Promise<Buffer>
}
