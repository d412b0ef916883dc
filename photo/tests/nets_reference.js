// The independent reference of tests/nets.rs: the three TF.js graph models run by TensorFlow.js
// itself (@tensorflow/tfjs, its pure-JavaScript CPU backend), on the same inputs as the Rust
// interpreter. It prints the constants that tests/nets.rs records.
//
// To rerun (outside the repository; nothing here is installed into it):
//
//   mkdir -p /tmp/tfjsref && (cd /tmp/tfjsref && npm install @tensorflow/tfjs@4.22.0)
//   # the photo inputs, written by the Rust test (raw little-endian f32, NHWC):
//   FACETOON_NETS_DUMP=/tmp/nets-inputs cargo test --release -p facetoon-photo --test all nets::dump_inputs
//   NODE_PATH=/tmp/tfjsref/node_modules node photo/tests/nets_reference.js ~/.cache/facetoon/models /tmp/nets-inputs
//
// `segment_add` is the selfie network's last node before its sigmoid (the logits), asked for
// too because the sigmoid saturates on the synthetic input.
// Each model gets a synthetic input (below, computed the same way in tests/nets.rs) and, when
// the input folder is given, the photo crop dumped there as NAME.f32.
'use strict';
const fs = require('fs');
const path = require('path');
const tf = require('@tensorflow/tfjs');

const MODELS = [
  { name: 'selfie', shape: [1, 256, 256, 3], outputs: ['activation_10', 'segment_add'], map: (b) => b },
  { name: 'gender', shape: [1, 64, 64, 1], outputs: ['Identity'], map: (b) => (b - 0.5) * 2 },
  {
    name: 'faceres',
    shape: [1, 224, 224, 3],
    outputs: ['gender_pred/Sigmoid', 'global_pooling/Mean', 'age_pred/Softmax'],
    map: (b) => b * 255,
  },
];

/// The synthetic input: b = ((3x + 5y + 71c) mod 256) / 255, mapped to the model's range.
function synthetic(m) {
  const [n, h, w, c] = m.shape;
  const data = new Float32Array(n * h * w * c);
  let i = 0;
  for (let y = 0; y < h; y++) {
    for (let x = 0; x < w; x++) {
      for (let ch = 0; ch < c; ch++) {
        data[i++] = m.map(((3 * x + 5 * y + 71 * ch) % 256) / 255);
      }
    }
  }
  return data;
}

async function load(dir, name) {
  const json = JSON.parse(fs.readFileSync(path.join(dir, `${name}.json`), 'utf8'));
  const weightSpecs = [];
  const buffers = [];
  for (const g of json.weightsManifest) {
    weightSpecs.push(...g.weights);
    for (const p of g.paths) buffers.push(fs.readFileSync(path.join(dir, p)));
  }
  const all = Buffer.concat(buffers);
  const weightData = all.buffer.slice(all.byteOffset, all.byteOffset + all.byteLength);
  return tf.loadGraphModel({
    load: async () => ({
      modelTopology: json.modelTopology,
      format: json.format,
      generatedBy: json.generatedBy,
      convertedBy: json.convertedBy,
      signature: json.signature,
      userDefinedMetadata: json.userDefinedMetadata,
      weightSpecs,
      weightData,
    }),
  });
}

/// The indices printed: a spread over the tensor plus the three largest values'.
function probes(v) {
  const n = v.length;
  const out = [0, Math.floor(n / 7), Math.floor(n / 3), Math.floor(n / 2), Math.floor((2 * n) / 3), n - 1];
  const top = [...v.keys()].sort((a, b) => v[b] - v[a] || a - b).slice(0, 3);
  return [...new Set([...out, ...top])].sort((a, b) => a - b);
}

function sum(a) {
  let s = 0;
  for (const v of a) s += v;
  return s;
}

async function main() {
  const [modelDir, inputDir] = process.argv.slice(2);
  if (!modelDir) throw new Error('usage: node nets_reference.js MODELS_DIR [INPUT_DIR]');
  await tf.setBackend('cpu');
  console.log(`// TensorFlow.js ${tf.version.tfjs}, backend ${tf.getBackend()}`);
  for (const m of MODELS) {
    const model = await load(modelDir, m.name);
    const inputs = [['synthetic', synthetic(m)]];
    const dumped = inputDir && path.join(inputDir, `${m.name}.f32`);
    if (dumped && fs.existsSync(dumped)) {
      const b = fs.readFileSync(dumped);
      inputs.push(['photo', new Float32Array(b.buffer.slice(b.byteOffset, b.byteOffset + b.byteLength))]);
    }
    for (const [kind, data] of inputs) {
      const x = tf.tensor(data, m.shape, 'float32');
      let ys = model.execute(x, m.outputs);
      if (!Array.isArray(ys)) ys = [ys];
      console.log(`// ${m.name}, ${kind} input (sum ${sum(data).toFixed(4)})`);
      for (let k = 0; k < ys.length; k++) {
        const v = ys[k].dataSync();
        const idx = probes(v);
        const vals = idx.map((i) => `(${i}, ${v[i].toPrecision(9)})`).join(', ');
        console.log(`//   output ${m.outputs[k]} shape [${ys[k].shape}]`);
        console.log(`Out { sum: ${sum(v).toPrecision(10)}, abs_sum: ${sum(v.map(Math.abs)).toPrecision(10)}, at: &[${vals}] },`);
      }
      tf.dispose([x, ...ys]);
    }
  }
}

main().catch((e) => {
  console.error(e);
  process.exit(1);
});
