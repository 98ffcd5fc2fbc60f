/**
 * #/moon — Akumulacja błędów zaokrągleń (DIGEST §1): the moon orbiting the earth 5° a frame, computed by the
 * lecture's three methods and by (b) as WebGL code writes it, side by side, at float64, float32 or k mantissa bits.
 *
 * The simulation (simulation.ts) is pure and tested in node; this file builds the page: four linked views on the
 * shared renderer, the time controls, the readouts, the plot and the pseudocode. Long advances run in slices inside
 * animation frames (never more than SLICE_MS at a time), show their progress and can be cancelled.
 */
import { formatNumber, translator } from '../../app/i18n'
import type { SceneDefinition } from '../../app/scene'
import { DisposeBag } from '../../render/dispose'
import { button, el, numberField, selectField } from '../../ui/controls'
import { pseudocode } from './pseudocode'
import { createErrorPlot, METHOD_COLORS, type ErrorPlot } from './plot'
import {
  createMoonMesh,
  frameAngle,
  METHODS,
  MoonSimulation,
  type AdvanceJob,
  type Measurement,
  type MethodId,
} from './model'
import {
  decode,
  defaults,
  encode,
  LIMITS,
  MAGNIFICATIONS,
  preset,
  PRESET_IDS,
  sameSimulation,
  simulationSettings,
  type MoonState,
} from './state'
import { strings } from './strings'
import { createMoonView, type MoonView } from './view'

/**
 * Work per animation frame (60 fps frames are 16.7 ms): while playing, the views must still be drawn; during a
 * jump only the progress bar changes, so the slice can take most of the frame and the page still answers.
 */
const SLICE_MS = 8
const JUMP_SLICE_MS = 14
/** Point-steps between two looks at the clock. */
const SLICE_UNITS = 20_000
/** While playing, the URL follows the frame at most this often (browsers throttle history.replaceState). */
const URL_INTERVAL_MS = 1000
const PLOT_INTERVAL_MS = 250
/** How long each pseudocode line stays highlighted when stepping one frame. */
const LINE_MS = 260

type JobKind = 'play' | 'jump' | 'seek' | 'step'

const SHAPE_SERIES = { a: 'shapeA', b: 'shapeB', c: 'shapeC', d: 'shapeD' } as const

const definition: SceneDefinition<MoonState> = {
  id: 'moon',
  defaults,
  decode,
  encode,
  mount(context, initial) {
    const t = translator(strings, context.lang)
    const lang = context.lang
    const bag = new DisposeBag()
    let state: MoonState = { ...initial }
    const mesh = createMoonMesh()
    let sim = new MoonSimulation(simulationSettings(state), mesh)
    let job: AdvanceJob | null = null
    let jobKind: JobKind | null = null
    let playing = false
    let stopLoop: (() => void) | null = null
    let lastUrlWrite = 0
    let lastPlotUpdate = 0
    let measurement: Measurement = sim.measure()
    let highlight: { index: number; timer: number } | null = null
    let disposed = false

    const methodName: Record<MethodId, string> = {
      a: t('methodA'),
      b: t('methodB'),
      c: t('methodC'),
      d: t('methodD'),
    }
    const shortName: Record<MethodId, string> = {
      a: t('shortA'),
      b: t('shortB'),
      c: t('shortC'),
      d: t('shortD'),
    }
    const num = (v: number, digits = 2): string => formatNumber(v, lang, digits)
    const stepText = (): string => formatNumber(state.step, lang, 3).replace(/[.,]?0+$/, '')

    // ----- the views -----

    const cards: HTMLElement[] = []
    const views = {} as Record<MethodId, MoonView>
    const overlays = {} as Record<
      MethodId,
      { numbers: HTMLElement; status: HTMLElement; magnified: HTMLElement }
    >
    const codeBlocks = {} as Record<MethodId, HTMLElement>
    const codeLines = {} as Record<MethodId, HTMLElement[]>
    const viewHeight = context.embed ? 'max(140px, 30vh)' : 'min(34vh, 320px)'
    for (const method of METHODS) {
      const numbers = el('div', {
        className: 'mono',
        attrs: { style: `font-size:${context.embed ? '0.75rem' : '1.05rem'};line-height:1.3` },
      })
      const status = el('div', { attrs: { style: 'font-weight:600;color:#b3261e' } })
      const magnified = el('div', { attrs: { style: 'font-weight:600' } })
      overlays[method] = { numbers, status, magnified }
      // Title and numbers above the view, not over it: the moon passes every corner of the picture.
      const header = el(
        'div',
        {
          className: 'moon-card-header',
          attrs: {
            style: `border-left:8px solid ${METHOD_COLORS[method]};padding:0.1rem 0.5rem;margin-bottom:0.25rem`,
          },
        },
        [
          el('div', {
            text: context.embed ? `(${method})` : shortName[method],
            attrs: { style: 'font-weight:700', title: methodName[method] },
          }),
          numbers,
          magnified,
          status,
        ],
      )
      const viewElement = el('div', {
        className: 'view',
        attrs: {
          tabindex: '0',
          role: 'img',
          'aria-label': t('view', { method: methodName[method] }),
          style: `height:${viewHeight};min-height:140px`,
        },
      })
      const code = el('pre', {
        className: 'pseudocode',
        attrs: { 'aria-label': t('pseudocode', { method: shortName[method] }) },
      })
      codeBlocks[method] = code
      const details = el('details', { attrs: context.embed ? {} : { open: '' } }, [
        el('summary', {
          text: t('pseudocode', { method: `(${method})` }),
          attrs: { style: 'font-size:0.85rem' },
        }),
        code,
      ])
      cards.push(el('div', { className: `moon-card moon-card-${method}` }, [header, viewElement, details]))
    }
    const viewsGrid = el(
      'div',
      {
        className: 'moon-views',
        attrs: {
          role: 'group',
          'aria-label': t('views'),
          style: 'display:grid;gap:0.5rem;grid-template-columns:repeat(2,minmax(0,1fr))',
        },
      },
      cards,
    )
    const plotBox = el('div', {
      className: 'moon-plot',
      text: t('plotLoading'),
      attrs: { style: 'min-height:160px' },
    })
    const plotSection = el('details', { attrs: { open: '' } }, [
      el('summary', { text: t('plotTitle') }),
      plotBox,
    ])
    // Opening or closing a <details> moves the views without resizing them: redraw them where they now are.
    bag.listen(viewsGrid, 'toggle', () => context.renderer.requestRender(), { capture: true })
    const scaleNote = el('p', {
      text: t('notToScale'),
      attrs: { style: 'margin:0.3rem 0;font-size:0.85rem;color:var(--muted)' },
    })
    const left = el(
      'div',
      {
        className: 'moon-main',
        attrs: { style: 'min-width:0;display:flex;flex-direction:column;gap:0.5rem' },
      },
      [viewsGrid, scaleNote, plotSection],
    )

    // ----- the panel -----

    const bigValue = (): HTMLElement =>
      el('output', { className: 'mono', attrs: { style: 'font-size:1.6rem;font-weight:700' } })
    const frameValue = bigValue()
    const angleValue = bigValue()
    const orbitsValue = bigValue()
    const big = el(
      'div',
      {
        className: 'moon-clock',
        attrs: { style: 'display:grid;grid-template-columns:auto 1fr;gap:0 0.75rem;align-items:baseline' },
      },
      [
        el('span', { text: t('frame') }),
        frameValue,
        el('span', { text: t('angle') }),
        angleValue,
        el('span', { text: t('orbits') }),
        orbitsValue,
      ],
    )

    const playButton = button(t('play'), () => togglePlay(), { 'aria-pressed': 'false', class: 'moon-play' })
    const backButton = button(t('stepBack'), () => step(-1), { class: 'moon-back' })
    const forwardButton = button(t('stepForward'), () => step(1), { class: 'moon-forward' })
    const resetButton = button(t('reset'), () => reset(), { class: 'moon-reset' })

    const speedField = numberField({
      label: t('speed'),
      value: state.speed,
      lang,
      ...LIMITS.speed,
      onChange: (speed) => setView({ speed }),
      className: 'moon-speed',
    })
    let jumpFrames = 72_000
    const jumpField = numberField({
      label: t('jumpBy'),
      value: jumpFrames,
      lang,
      ...LIMITS.jump,
      onChange: (n) => (jumpFrames = n),
      className: 'moon-jump-frames',
    })
    const jumpButton = button(t('jump'), () => jump(jumpFrames), { class: 'moon-jump' })
    jumpField.element.append(jumpButton)
    const progressBar = el('progress', { attrs: { max: '1', value: '0', style: 'flex:1;min-width:6rem' } })
    const progressText = el('span', { className: 'mono', attrs: { 'aria-live': 'polite' } })
    const cancelButton = button(t('cancel'), () => cancel(), { class: 'moon-cancel' })
    const progressRow = el('div', { className: 'row moon-progress', attrs: { hidden: '' } }, [
      progressBar,
      cancelButton,
      progressText,
    ])
    const cancelledText = el('div', {
      className: 'moon-cancelled',
      attrs: { role: 'status', style: 'font-size:0.85rem' },
    })

    const precisionSelect = selectField({
      label: t('precision'),
      value: state.precision,
      options: [
        { value: 'float64', label: t('float64') },
        { value: 'float32', label: t('float32') },
        { value: 'bits', label: t('bitsOption') },
      ],
      onChange: (precision) => setSimulation({ precision }),
      className: 'moon-precision',
    })
    const bitsField = numberField({
      label: t('bits'),
      value: state.bits,
      lang,
      ...LIMITS.bits,
      slider: { step: 1, min: 4, max: 30 },
      // Moving the bits slider means "emulate k bits".
      onChange: (bits) => setSimulation({ bits, precision: 'bits' }),
      className: 'moon-bits',
    })
    const stepField = numberField({
      label: t('step'),
      value: state.step,
      lang,
      ...LIMITS.step,
      digits: 3,
      unit: '°',
      slider: { step: 0.5, min: 0.5, max: 30 },
      onChange: (stepDegrees) => setSimulation({ step: stepDegrees }),
      className: 'moon-step',
    })
    const repairField = numberField({
      label: t('repair'),
      value: state.repair,
      lang,
      ...LIMITS.repair,
      onChange: (repair) => setSimulation({ repair }),
      className: 'moon-repair',
    })
    const bySelect = selectField({
      label: t('repairBy'),
      value: state.by,
      options: [
        { value: 'rows', label: t('rows') },
        { value: 'columns', label: t('columns') },
      ],
      onChange: (by) => setSimulation({ by }),
      className: 'moon-by',
    })
    const magnifySelect = selectField({
      label: t('magnify'),
      value: String(state.magnify) as `${number}`,
      options: MAGNIFICATIONS.map((m) => ({
        value: String(m) as `${number}`,
        label: m === 1 ? t('trueScale') : `×${num(m, 0)}`,
      })),
      onChange: (value) => setView({ magnify: Number(value) }),
      className: 'moon-magnify',
    })

    const presetLabels = [t('presetSlide'), t('presetFloat32'), t('presetCollapse'), t('presetRepair')]
    const presetButtons = el(
      'div',
      { className: 'row moon-presets' },
      presetLabels.map((label, i) =>
        button(`${i + 1}. ${label}`, () => applyPreset(i), { class: `moon-preset-${PRESET_IDS[i]}` }),
      ),
    )

    // The table of errors, one row per method.
    const cells = {} as Record<MethodId, HTMLTableCellElement[]>
    const table = el(
      'table',
      { className: 'data moon-errors', attrs: { style: 'width:100%;font-size:0.8rem' } },
      [
        el('thead', {}, [
          el(
            'tr',
            {},
            [t('method'), t('radiusError'), t('shapeError'), t('orthoError'), t('det')].map((h) =>
              el('th', { text: h, attrs: { scope: 'col', style: 'padding:0.15rem 0.3rem' } }),
            ),
          ),
        ]),
        el(
          'tbody',
          {},
          METHODS.map((method) => {
            cells[method] = [0, 1, 2, 3].map(() =>
              el('td', { className: 'mono', attrs: { style: 'padding:0.15rem 0.3rem' } }),
            )
            return el('tr', { className: `moon-row-${method}` }, [
              el('th', {
                text: `(${method})`,
                attrs: { scope: 'row', style: `border-left:6px solid ${METHOD_COLORS[method]}` },
              }),
              ...cells[method],
            ])
          }),
        ),
      ],
    )
    const statusList = el('div', {
      className: 'moon-status',
      attrs: { style: 'font-size:0.9rem;display:grid;gap:0.2rem' },
    })

    const panel = el('div', { className: 'panel moon-panel' }, [
      big,
      el('div', { className: 'row' }, [playButton, backButton, forwardButton, resetButton]),
      speedField.element,
      jumpField.element,
      progressRow,
      cancelledText,
      el('h3', { text: t('presets') }),
      presetButtons,
      precisionSelect.element,
      bitsField.element,
      stepField.element,
      repairField.element,
      bySelect.element,
      magnifySelect.element,
      el('h3', { text: t('readoutsTitle') }),
      el('div', { attrs: { style: 'overflow-x:auto' } }, [table]),
      el('p', { text: t('shapeHint'), attrs: { style: 'margin:0;font-size:0.8rem;color:var(--muted)' } }),
      statusList,
      el('p', { className: 'note', text: t('noteC') }),
      el('p', { className: 'note', text: t('notePeriodic') }),
      el('p', { className: 'note', text: t('noteRepair') }),
    ])
    context.root.append(el('div', { className: 'scene-layout moon-layout' }, [left, panel]))

    for (const method of METHODS) {
      const viewElement = cards[METHODS.indexOf(method)].querySelector<HTMLElement>('.view')!
      views[method] = createMoonView(context.renderer, viewElement, mesh, METHOD_COLORS[method])
      bag.add(() => views[method].dispose())
    }
    // Linked cameras: turning one view turns them all.
    let syncing = false
    for (const method of METHODS) {
      const source = views[method].stage
      const onChange = (): void => {
        if (syncing) return
        syncing = true
        for (const other of METHODS) {
          const stage = views[other].stage
          if (stage === source) continue
          stage.camera.position.copy(source.camera.position)
          stage.camera.quaternion.copy(source.camera.quaternion)
          stage.controls?.target.copy(source.controls!.target)
          stage.controls?.update()
        }
        syncing = false
      }
      source.controls?.addEventListener('change', onChange)
      bag.add(() => source.controls?.removeEventListener('change', onChange))
    }

    const plot: ErrorPlot = createErrorPlot(
      plotBox,
      [
        ...METHODS.map((m) => ({
          id: SHAPE_SERIES[m],
          label: t('plotShape', { method: `(${m})` }),
          color: METHOD_COLORS[m],
          dashed: false,
        })),
        {
          id: 'orthoB' as const,
          label: t('plotOrtho', { method: '(b)' }),
          color: METHOD_COLORS.b,
          dashed: true,
        },
        {
          id: 'orthoD' as const,
          label: t('plotOrtho', { method: '(d)' }),
          color: METHOD_COLORS.d,
          dashed: true,
        },
      ],
      lang,
      t('plotFrame'),
      context.embed ? 150 : 220,
    )
    bag.add(() => plot.destroy())

    // ----- showing the state -----

    const renderCode = (): void => {
      for (const method of METHODS) {
        const repairLine =
          state.repair > 0 && method !== 'c'
            ? method === 'a'
              ? t('repairLineA', { n: state.repair })
              : t('repairLineB', { n: state.repair, by: t(state.by) })
            : null
        const code = pseudocode(method, stepText(), repairLine)
        codeLines[method] = code.lines.map((line) => el('span', { className: 'line', text: line }))
        codeBlocks[method].replaceChildren(...codeLines[method])
      }
      markCurrentLines()
    }

    const markCurrentLines = (): void => {
      for (const method of METHODS) {
        const repairLine = state.repair > 0 && method !== 'c' ? '' : null
        const code = pseudocode(method, '', repairLine)
        const current = highlight
          ? code.sequence[Math.min(highlight.index, code.sequence.length - 1)]
          : code.record
        codeLines[method]?.forEach((line, i) => line.classList.toggle('current', i === current))
      }
    }

    const showStatus = (): void => {
      const lines: string[] = []
      const orbitsOf = (frames: number): string => num((frames * state.step) / 360, 1)
      for (const method of ['a', 'b', 'd'] as const) {
        const frame = sim.overflow[method]
        if (frame !== null) lines.push(t('overflow', { method: `(${method})`, frame: num(frame, 0) }))
      }
      if (sim.periodicity.a !== null)
        lines.push(t('periodicA', { frames: num(sim.periodicity.a, 0), orbits: orbitsOf(sim.periodicity.a) }))
      for (const method of ['b', 'd'] as const) {
        const period = sim.periodicity[method]
        if (period !== null)
          lines.push(
            t('periodicMatrix', { method: `(${method})`, frames: num(period, 0), orbits: orbitsOf(period) }),
          )
      }
      if (lines.length === 0 && sim.frame > 0) lines.push(t('notPeriodic'))
      statusList.replaceChildren(...lines.map((text) => el('div', { text })))
    }

    const showProgress = (): void => {
      if (!job || jobKind === 'play' || jobKind === 'step') {
        progressRow.hidden = true
        return
      }
      progressRow.hidden = false
      progressBar.value = job.progress
      progressText.textContent = t('computing', {
        percent: Math.floor(100 * job.progress),
        target: num(job.target, 0),
      })
    }

    const updateDisplay = (): void => {
      measurement = sim.measure()
      const m = measurement
      const theta = frameAngle(sim.frame, state.step)
      frameValue.textContent = num(sim.frame, 0)
      angleValue.textContent = `${num((((sim.frame * state.step) % 360) + 360) % 360, 1)}°`
      orbitsValue.textContent = num((sim.frame * state.step) / 360, 2)
      const initial = sim.initial
      const points: Record<MethodId, ArrayLike<number>> = {
        a: sim.pointsA,
        b: sim.pointsB(new Float64Array(sim.initial.length)),
        c: sim.pointsC(new Float64Array(sim.initial.length)),
        d: sim.pointsD(new Float32Array(sim.initial.length)),
      }
      for (const method of METHODS) {
        const drawn = views[method].show(
          points[method],
          method === 'd' ? sim.initialFloat32 : initial,
          theta,
          state.magnify,
        )
        const o = overlays[method]
        o.numbers.textContent = `|P|−r ${num(m.radius[method])} r · ${t('shapeError')} ${num(m.shape[method])} r`
        o.magnified.textContent = state.magnify > 1 ? t('magnified', { factor: num(state.magnify, 0) }) : ''
        const overflow = method === 'c' ? null : sim.overflow[method]
        o.status.textContent =
          overflow !== null
            ? t('overflow', { method: `(${method})`, frame: num(overflow, 0) })
            : drawn
              ? ''
              : '⚠ |P| > 50 r'
        const row = cells[method]
        row[0].textContent = num(m.radius[method])
        row[1].textContent = num(m.shape[method])
        row[2].textContent = method === 'b' || method === 'd' ? num(m.orthonormality[method]) : '—'
        row[3].textContent = method === 'b' || method === 'd' ? num(m.determinant[method], 5) : '—'
      }
      showStatus()
      markCurrentLines()
      const now = performance.now()
      if (!playing || now - lastPlotUpdate > PLOT_INTERVAL_MS) {
        lastPlotUpdate = now
        plot.update(sim.history)
      }
    }

    const report = (force: boolean): void => {
      const now = performance.now()
      if (!force && now - lastUrlWrite < URL_INTERVAL_MS) return
      lastUrlWrite = now
      state = { ...state, frame: sim.frame }
      context.stateChanged(state)
    }

    const showPlaying = (): void => {
      playButton.textContent = playing ? t('pause') : t('play')
      playButton.setAttribute('aria-pressed', String(playing))
    }

    // ----- running -----

    const tick = (): void => {
      if (disposed) return
      if (!job && playing) startJob(sim.frame + state.speed, 'play')
      if (job) {
        const deadline =
          performance.now() + (jobKind === 'jump' || jobKind === 'seek' ? JUMP_SLICE_MS : SLICE_MS)
        while (!job.run(SLICE_UNITS) && performance.now() < deadline);
        if (job.done) {
          const kind = jobKind
          job = null
          jobKind = null
          updateDisplay()
          showProgress()
          report(kind !== 'play')
        } else showProgress()
      }
      if (!job && !playing && !highlight) stopAnimation()
    }
    // Our own frame loop, not renderer.animate: a long jump changes only the progress bar, so the 3D views are
    // redrawn only when the display changes (updateDisplay asks for it), not after every slice.
    const ensureLoop = (): void => {
      if (stopLoop) return
      let request = 0
      const frame = (): void => {
        request = requestAnimationFrame(frame)
        tick()
      }
      request = requestAnimationFrame(frame)
      stopLoop = () => cancelAnimationFrame(request)
    }
    const stopAnimation = (): void => {
      stopLoop?.()
      stopLoop = null
    }
    bag.add(() => stopAnimation())

    const startJob = (target: number, kind: JobKind): void => {
      job = sim.advance(Math.min(target, LIMITS.frame.max))
      jobKind = kind
      cancelledText.textContent = ''
      showProgress()
      ensureLoop()
    }

    const cancel = (): void => {
      if (!job) return
      const wasJump = jobKind === 'jump' || jobKind === 'seek'
      job = null
      jobKind = null
      playing = false
      showPlaying()
      showProgress()
      if (wasJump) cancelledText.textContent = t('cancelled')
      updateDisplay()
      report(true)
    }

    const stopHighlight = (): void => {
      if (highlight) window.clearTimeout(highlight.timer)
      highlight = null
    }
    bag.add(stopHighlight)

    /** Walks the highlight through the lines that run between two frames. */
    const animateLines = (): void => {
      stopHighlight()
      if (context.reducedMotion) return
      const longest = Math.max(
        ...METHODS.map((m) => pseudocode(m, '', state.repair > 0 && m !== 'c' ? '' : null).sequence.length),
      )
      const advanceLine = (index: number): void => {
        if (disposed) return
        if (index >= longest) {
          highlight = null
          markCurrentLines()
          return
        }
        highlight = { index, timer: window.setTimeout(() => advanceLine(index + 1), LINE_MS) }
        markCurrentLines()
      }
      advanceLine(0)
    }

    function togglePlay(): void {
      if (job && jobKind !== 'play') return // a jump is running; Cancel stops it
      playing = !playing
      stopHighlight()
      showPlaying()
      if (playing) ensureLoop()
      else {
        report(true)
        markCurrentLines()
      }
    }

    function step(direction: 1 | -1): void {
      if (job && jobKind !== 'play') return
      playing = false
      showPlaying()
      job = null
      if (direction === 1) {
        sim.advanceNow(sim.frame + 1)
        updateDisplay()
        report(true)
        animateLines()
      } else if (sim.frame > 0) {
        // Incremental methods cannot run backwards: recompute from frame 0.
        const target = sim.frame - 1
        sim.reset()
        startJob(target, 'seek')
      }
    }

    function reset(): void {
      job = null
      jobKind = null
      playing = false
      stopHighlight()
      showPlaying()
      sim.reset()
      showProgress()
      updateDisplay()
      report(true)
    }

    function jump(frames: number): void {
      if (job && jobKind !== 'play') return
      startJob(sim.frame + frames, 'jump')
    }

    /** A simulation setting changed: a new simulation from frame 0. */
    function setSimulation(change: Partial<MoonState>): void {
      const next = { ...state, ...change }
      if (sameSimulation(state, next)) {
        state = next
        return
      }
      job = null
      jobKind = null
      state = { ...next, frame: 0 }
      sim = new MoonSimulation(simulationSettings(state), mesh)
      if (change.precision) precisionSelect.set(state.precision)
      renderCode()
      showProgress()
      updateDisplay()
      report(true)
    }

    function setView(change: Partial<MoonState>): void {
      state = { ...state, ...change }
      updateDisplay()
      report(true)
    }

    const syncFields = (): void => {
      precisionSelect.set(state.precision)
      bitsField.set(state.bits)
      stepField.set(state.step)
      repairField.set(state.repair)
      bySelect.set(state.by)
      speedField.set(state.speed)
      magnifySelect.set(String(state.magnify) as `${number}`)
    }

    function applyPreset(index: number): void {
      const id = PRESET_IDS[index]
      if (!id) return
      const { state: next, play } = preset(id)
      job = null
      jobKind = null
      stopHighlight()
      state = { ...next, frame: 0 }
      sim = new MoonSimulation(simulationSettings(state), mesh)
      syncFields()
      renderCode()
      playing = play && !context.reducedMotion
      showPlaying()
      updateDisplay()
      if (next.frame > 0) startJob(next.frame, 'seek')
      else report(true)
      if (playing) ensureLoop()
    }

    // ----- start -----

    renderCode()
    showPlaying()
    updateDisplay()
    if (initial.frame > 0) startJob(initial.frame, 'seek')

    bag.add(() => {
      disposed = true
      job = null
    })

    return {
      presets: presetLabels,
      applyPreset,
      togglePlay,
      step,
      shortcuts: [
        { key: 'r', label: t('keyReset') },
        { key: 'j', label: t('keyJump') },
        { key: 'Esc', label: t('keyCancel') },
        { key: '←', label: t('keyBack') },
      ],
      onKey(event) {
        if (event.key === 'r') {
          reset()
          return true
        }
        if (event.key === 'j') {
          jump(jumpFrames)
          return true
        }
        if (event.key === 'Escape' && job) {
          cancel()
          return true
        }
        return false
      },
      inspect: () => ({
        state: { ...state, frame: sim.frame },
        frame: sim.frame,
        angleDegrees: (((sim.frame * state.step) % 360) + 360) % 360,
        playing,
        busy: job ? { kind: jobKind, progress: job.progress, target: job.target } : null,
        roundingUnit: sim.rounding.unit,
        errors: {
          radius: measurement.radius,
          shape: measurement.shape,
          orthonormality: measurement.orthonormality,
          determinant: measurement.determinant,
        },
        overflow: { ...sim.overflow },
        periodicity: { ...sim.periodicity },
        history: { length: sim.history.length, stride: sim.history.stride },
        pointCount: mesh.pointCount,
      }),
      dispose: () => {
        bag.dispose()
        context.root.replaceChildren()
      },
    }
  },
}

export default definition
