import { describeHostileUrls } from '../hostile-url'
import { PRESETS, defaults, decodeState as decode, encodeState as encode } from '../../src/scenes/euler/state'

describeHostileUrls('euler', { decode, encode, defaults, presets: PRESETS })
