import { describeHostileUrls } from '../hostile-url'
import {
  PRESETS,
  defaults,
  decodeState as decode,
  encodeState as encode,
} from '../../src/scenes/gimbal/state'

describeHostileUrls('gimbal', { decode, encode, defaults, presets: PRESETS })
