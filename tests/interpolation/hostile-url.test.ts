import { describeHostileUrls } from '../hostile-url'
import { PRESETS, defaults, decode, encode } from '../../src/scenes/interpolation/state'

describeHostileUrls('interpolation', { decode, encode, defaults, presets: PRESETS })
