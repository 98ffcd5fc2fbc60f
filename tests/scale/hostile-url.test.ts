import { describeHostileUrls } from '../hostile-url'
import { PRESETS, defaults, decode, encode } from '../../src/scenes/scale/state'

describeHostileUrls('scale', { decode, encode, defaults, presets: PRESETS })
