import { describeHostileUrls } from '../hostile-url'
import { PRESETS, defaults, decode, encode } from '../../src/scenes/gimbal/state'

describeHostileUrls('gimbal', { decode, encode, defaults, presets: PRESETS })
