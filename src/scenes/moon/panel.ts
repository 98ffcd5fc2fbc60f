/**
 * The moon scene's DOM: the toolbar's time buttons, each view's caption band, the readouts (the clock, the table
 * of errors, periodicity and overflow) and the controls (speed, jump, the simulation's settings). No three.js.
 */
import { formatNumber, type Lang, type Translate } from '../../ui/i18n'
import type { MountedScene, SceneContext } from '../../app/scene'
import type { SceneFrame } from '../../ui/scene-frame'
import type { SceneState } from '../../ui/scene-state'
import { button, el, numberField, readout, selectField } from '../../ui/controls'
import { METHODS, type Measurement, type MethodId, type MoonSimulation } from './model'
import type { MoonEvents } from './events'
import { createMoonNotes } from './notes'
import { paintMethod } from './colors'
import type { JobKind, JobProgress, MoonRunner } from './runner'
import { FIELD_KEYS, LIMITS, MAGNIFICATIONS, type MoonState } from './state'
import { statusLines } from './status'
import type { MoonKey } from './strings'

export interface PanelActions {
  togglePlay(): void
  step(direction: 1 | -1): void
  reset(): void
  jump(frames: number): void
  cancel(): void
  /** A simulation setting (restarts it) or a view setting. */
  change(patch: Partial<MoonState>): void
}

/** What the panel needs of the mounted scene (index.ts). */
export interface MoonScene extends MountedScene {
  readonly store: SceneState<MoonState>
  readonly t: Translate<MoonKey>
  readonly bands: Readonly<Record<MethodId, HTMLElement>>
  readonly actions: PanelActions
  readonly runner: MoonRunner
  /** The simulation, its settings, its last measurement and which views drew (null before the first frame). */
  sim(): MoonSimulation
  simState(): Readonly<MoonState>
  measurement(): Measurement
  drawn(): Readonly<Record<MethodId, boolean>> | null
  /** What the scene tells its panel besides the state. */
  readonly events: MoonEvents
}

/** The panel (the toolbar, bands, readouts and controls) and the notes (the plot and the pseudocode). */
export async function createPanel(context: SceneContext<MoonState>, scene: MoonScene): Promise<void> {
  // The runner's long jumps (advance.ts) load with the panel, so a jump does not wait for them.
  await import('./advance')
  if (context.bag.disposed) return
  const { bag, frame, lang } = context
  const { t, events, runner } = scene
  const panel = createMoonPanel(frame, scene.bands, t, lang, scene.actions, context.embed)
  const notes = createMoonNotes(frame.notes, t, lang, context)
  bag.add(() => notes.dispose())
  const showFrame = (): void => {
    const drawn = scene.drawn()
    if (drawn) panel.show(scene.sim(), scene.store.value, scene.measurement(), drawn)
    notes.updatePlot(scene.sim().history, runner.playing)
  }
  bag.add(scene.store.watch({ keys: FIELD_KEYS, run: (state) => panel.sync(state) }))
  panel.playing(runner.playing)
  notes.renderCode(scene.simState())
  showFrame()
  bag.add(events.shown.listen(showFrame))
  bag.add(events.progress.listen((job, kind) => panel.progress(job, kind)))
  bag.add(
    events.playing.listen((playing) => {
      notes.stopHighlight()
      panel.playing(playing)
    }),
  )
  bag.add(events.cancelled.listen(() => panel.cancelled()))
  bag.add(events.stepped.listen(() => notes.animateLines(scene.store.value)))
  bag.add(events.rebuilt.listen((state) => notes.renderCode(state)))
  bag.add(events.presetApplied.listen(() => notes.stopHighlight()))
  bag.add(events.jumpAsked.listen(() => runner.jump(panel.jumpFrames())))
}

interface MoonPanel {
  /** Shows the state in the fields. */
  sync(state: Readonly<MoonState>): void
  /** The clock, the bands, the table and the status at the simulation's frame. */
  show(
    sim: MoonSimulation,
    state: Readonly<MoonState>,
    m: Measurement,
    drawn: Readonly<Record<MethodId, boolean>>,
  ): void
  progress(job: JobProgress | null, kind: JobKind | null): void
  playing(playing: boolean): void
  cancelled(): void
  /** The frames a jump takes (the field). */
  jumpFrames(): number
}

/** A toolbar button: its words, or (embedded, where the toolbar is short) its glyph; the name stays whole. */
function toolButton(glyph: string, label: string, onClick: () => void, className: string): HTMLButtonElement {
  const b = button('', onClick, { class: `${className} moon-tool` })
  setToolLabel(b, glyph, label)
  return b
}

function setToolLabel(b: HTMLButtonElement, glyph: string, label: string): void {
  b.replaceChildren(
    el('span', { className: 'tool-glyph', text: glyph, attrs: { 'aria-hidden': 'true' } }),
    el('span', { className: 'tool-text', text: label }),
  )
  b.setAttribute('aria-label', label)
  b.title = label
}

function createMoonPanel(
  frame: SceneFrame,
  bands: Readonly<Record<MethodId, HTMLElement>>,
  t: Translate<MoonKey>,
  lang: Lang,
  actions: PanelActions,
  embed: boolean,
): MoonPanel {
  const num = (v: number, digits = 2): string => formatNumber(v, lang, digits)
  const methodName = (m: MethodId): string => t(`method${m.toUpperCase()}` as 'methodA')
  const shortName = (m: MethodId): string => t(`short${m.toUpperCase()}` as 'shortA')

  // ----- toolbar -----
  const playButton = toolButton('▶', t('play'), () => actions.togglePlay(), 'moon-play')
  playButton.setAttribute('aria-pressed', 'false')
  frame.toolbar.append(
    playButton,
    toolButton('←', t('stepBack'), () => actions.step(-1), 'moon-back'),
    toolButton('→', t('stepForward'), () => actions.step(1), 'moon-forward'),
    toolButton('⇤', t('reset'), () => actions.reset(), 'moon-reset'),
  )

  // ----- the bands under the views: the method, its colour, its errors, what went wrong -----
  const band = {} as Record<MethodId, { numbers: HTMLElement; magnified: HTMLElement; status: HTMLElement }>
  for (const method of METHODS) {
    const numbers = el('span', { className: 'moon-numbers mono' })
    const magnified = el('span', { className: 'moon-magnified' })
    const status = el('span', { className: 'moon-status-line' })
    band[method] = { numbers, magnified, status }
    bands[method].classList.add('moon-band', `moon-band-${method}`)
    bands[method].append(
      el('span', {
        className: 'moon-title moon-title-short compact-only',
        text: embed ? `(${method})` : shortName(method),
        attrs: { title: methodName(method) },
      }),
      // The slide's full title, on the page (lecture, embedded and on a phone the band is one line: the notes have it).
      el('span', { className: 'moon-title moon-title-full page-only', text: methodName(method) }),
      magnified,
      status,
      numbers,
    )
  }

  // ----- readouts: the clock, the table of errors, periodicity and overflow -----
  const frameValue = readout(t('frame'), 'moon-clock-frame', { large: true })
  const angleValue = readout(t('angle'), 'moon-clock-angle', { large: true })
  const orbitsValue = readout(t('orbits'), 'moon-clock-orbits', { large: true })
  const cells = {} as Record<MethodId, HTMLTableCellElement[]>
  const table = el('table', { className: 'data moon-errors' }, [
    el('thead', {}, [
      el(
        'tr',
        {},
        [t('method'), t('radiusError'), t('shapeError'), t('orthoError'), t('det')].map((h) =>
          el('th', { text: h, attrs: { scope: 'col' } }),
        ),
      ),
    ]),
    el(
      'tbody',
      {},
      METHODS.map((method) => {
        cells[method] = [0, 1, 2, 3].map(() => el('td', { className: 'mono' }))
        return el('tr', { className: `moon-row-${method}` }, [
          paintMethod(
            el('th', { className: `moon-method-${method}`, text: `(${method})`, attrs: { scope: 'row' } }),
            method,
          ),
          ...cells[method],
        ])
      }),
    ),
  ])
  const statusList = el('div', { className: 'moon-status' })
  /** The readouts' table: faded and aria-busy while a long run computes the frame it will show (issue 27). */
  const tableBox = el('div', { className: 'moon-table-box' }, [table])
  frame.readouts.append(
    el('div', { className: 'moon-clock' }, [frameValue.element, angleValue.element, orbitsValue.element]),
    el('h3', { className: 'moon-readouts-title', text: t('readoutsTitle') }),
    tableBox,
    el('p', { className: 'hint', text: t('shapeHint') }),
    statusList,
  )

  // ----- controls -----
  const speedField = numberField({
    label: t('speed'),
    value: 1,
    lang,
    ...LIMITS.speed,
    onChange: (speed) => actions.change({ speed }),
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
  jumpField.element.append(button(t('jump'), () => actions.jump(jumpFrames), { class: 'moon-jump' }))
  const progressBar = el('progress', { className: 'moon-progress-bar', attrs: { max: '1', value: '0' } })
  const progressText = el('span', { className: 'mono', attrs: { 'aria-live': 'polite' } })
  const progressRow = el('div', { className: 'row moon-progress', attrs: { hidden: '' } }, [
    progressBar,
    button(t('cancel'), () => actions.cancel(), { class: 'moon-cancel' }),
    progressText,
  ])
  const cancelledText = el('div', { className: 'moon-cancelled', attrs: { role: 'status' } })
  const precisionSelect = selectField({
    label: t('precision'),
    value: 'float64',
    options: [
      { value: 'float64', label: t('float64') },
      { value: 'float32', label: t('float32') },
      { value: 'bits', label: t('bitsOption') },
    ],
    onChange: (precision) => actions.change({ precision }),
    className: 'moon-precision',
  })
  const bitsField = numberField({
    label: t('bits'),
    value: 8,
    lang,
    ...LIMITS.bits,
    slider: LIMITS.bitsSlider,
    // Moving the bits slider means "emulate k bits".
    onChange: (bits) => actions.change({ bits, precision: 'bits' }),
    className: 'moon-bits',
  })
  const stepField = numberField({
    label: t('step'),
    value: 5,
    lang,
    ...LIMITS.step,
    digits: 3,
    unit: '°',
    slider: LIMITS.stepSlider,
    onChange: (step) => actions.change({ step }),
    className: 'moon-step',
  })
  const repairField = numberField({
    label: t('repair'),
    value: 0,
    lang,
    ...LIMITS.repair,
    onChange: (repair) => actions.change({ repair }),
    className: 'moon-repair',
  })
  const bySelect = selectField({
    label: t('repairBy'),
    value: 'rows',
    options: [
      { value: 'rows', label: t('rows') },
      { value: 'columns', label: t('columns') },
    ],
    onChange: (by) => actions.change({ by }),
    className: 'moon-by',
  })
  const magnifySelect = selectField({
    label: t('magnify'),
    value: '1' as `${number}`,
    options: MAGNIFICATIONS.map((m) => ({
      value: String(m) as `${number}`,
      label: m === 1 ? t('trueScale') : `×${num(m, 0)}`,
    })),
    onChange: (value) => actions.change({ magnify: Number(value) }),
    className: 'moon-magnify',
  })
  frame.controls.append(
    el('div', { className: 'panel moon-panel' }, [
      speedField.element,
      jumpField.element,
      progressRow,
      cancelledText,
      precisionSelect.element,
      bitsField.element,
      stepField.element,
      repairField.element,
      bySelect.element,
      magnifySelect.element,
    ]),
  )

  return {
    sync(state) {
      precisionSelect.set(state.precision)
      bitsField.set(state.bits)
      stepField.set(state.step)
      repairField.set(state.repair)
      bySelect.set(state.by)
      speedField.set(state.speed)
      magnifySelect.set(String(state.magnify) as `${number}`)
    },
    show(sim, state, m, drawn) {
      frameValue.set(num(sim.frame, 0))
      angleValue.set(`${num((((sim.frame * state.step) % 360) + 360) % 360, 1)}°`)
      orbitsValue.set(num((sim.frame * state.step) / 360, 2))
      for (const method of METHODS) {
        const b = band[method]
        b.numbers.textContent = `|P|−r ${num(m.radius[method])} r · ${t('shapeError')} ${num(m.shape[method])} r`
        b.magnified.textContent = state.magnify > 1 ? t('magnified', { factor: num(state.magnify, 0) }) : ''
        const overflow = method === 'c' ? null : sim.overflow[method]
        b.status.textContent =
          overflow !== null
            ? t('overflow', { method: `(${method})`, frame: num(overflow, 0) })
            : drawn[method]
              ? ''
              : '⚠ |P| > 50 r'
        const row = cells[method]
        row[0].textContent = num(m.radius[method])
        row[1].textContent = num(m.shape[method])
        row[2].textContent = method === 'b' || method === 'd' ? num(m.orthonormality[method]) : '—'
        row[3].textContent = method === 'b' || method === 'd' ? num(m.determinant[method], 5) : '—'
      }
      statusList.replaceChildren(
        ...statusLines(
          { frame: sim.frame, step: state.step, overflow: sim.overflow, periodicity: sim.periodicity },
          lang,
          t,
        ).map((text) => el('div', { text })),
      )
    },
    progress(job, kind) {
      if (job) cancelledText.textContent = ''
      const long = job !== null && (kind === 'seek' || kind === 'jump')
      tableBox.classList.toggle('moon-stale', long)
      tableBox.setAttribute('aria-busy', String(long))
      if (!job || !long) {
        progressRow.hidden = true
        return
      }
      progressRow.hidden = false
      progressBar.value = job.progress
      progressText.textContent = t('computing', {
        percent: Math.floor(100 * job.progress),
        target: num(job.target, 0),
      })
    },
    playing(playing) {
      setToolLabel(playButton, playing ? '‖' : '▶', playing ? t('pause') : t('play'))
      playButton.setAttribute('aria-pressed', String(playing))
    },
    cancelled() {
      cancelledText.textContent = t('cancelled')
    },
    jumpFrames: () => jumpFrames,
  }
}
