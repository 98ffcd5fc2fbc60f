import { describeHostileUrls } from '../hostile-url'
import { PRESETS, defaults, decode, encode } from '../../src/scenes/axis-angle/state'

describeHostileUrls('axis-angle', { decode, encode, defaults, presets: PRESETS })
