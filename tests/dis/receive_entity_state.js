// Receives the drop's DIS Entity State PDUs (realtime_drop --dis) and
// decodes each with open-dis's DIS 7 reader (npm's open-dis, installed in
// the build tree by the ctest fixture Npm.InstallOpenDis), checking what
// a DIS receiver sees: the header, the entity, the marking, the dead
// reckoning algorithm, and the location on the WGS84 Earth near the
// release point and descending.
//   node receive_entity_state.js NPM_DIR PORT COUNT LAT_DEG LON_DEG HEIGHT_M SITE:APP:ENTITY EXERCISE MARKING FORCE
// Prints one line per check that fails ("FAIL: ...") or "PASS" at the end.
'use strict';
const dgram = require('dgram');
const path = require('path');
const [npmDir, port, count, lat0, lon0, h0, entity, exercise, expectedMarking, force] =
  process.argv.slice(2);
const [site, application, number] = entity.split(':').map(Number);
global.dis = {};  // open-dis's DIS 7 bundle fills this namespace
require(path.join(npmDir, 'node_modules', 'open-dis', 'dist', 'dis7.min.js'));

// ECEF to geodetic latitude and height (WGS84), by iteration on the latitude.
function geodetic(x, y, z) {
  const a = 6378137.0, f = 1 / 298.257223563, e2 = f * (2 - f);
  const p = Math.hypot(x, y);
  let lat = Math.atan2(z, p * (1 - e2)), h = 0;
  for (let i = 0; i < 10; ++i) {
    const n = a / Math.sqrt(1 - e2 * Math.sin(lat) ** 2);
    h = p / Math.cos(lat) - n;
    lat = Math.atan2(z, p * (1 - e2 * n / (n + h)));
  }
  return {lat: lat * 180 / Math.PI, lon: Math.atan2(y, x) * 180 / Math.PI, h};
}

const failures = [];
const fail = (why) => { if (failures.length < 20) failures.push(why); };
let received = 0, lastHeight = Infinity, lastTime = -1;
const sock = dgram.createSocket('udp4');
const finish = () => {
  sock.close();
  if (received < Number(count)) fail(`received ${received} PDUs, expected at least ${count}`);
  for (const f of failures) console.log('FAIL: ' + f);
  console.log(`received ${received} entity state PDUs`);
  if (failures.length === 0) console.log('PASS');
  process.exit(failures.length === 0 ? 0 : 1);
};
const timer = setTimeout(finish, 20000);
sock.on('message', (msg) => {
  ++received;
  const buffer = msg.buffer.slice(msg.byteOffset, msg.byteOffset + msg.length);
  const pdu = new dis.EntityStatePdu();
  pdu.initFromBinary(new dis.InputStream(buffer));
  if (msg.length !== 144) fail(`a datagram of ${msg.length} bytes`);
  if (pdu.protocolVersion !== 7 || pdu.pduType !== 1 || pdu.protocolFamily !== 1)
    fail(`header ${pdu.protocolVersion}/${pdu.pduType}/${pdu.protocolFamily}`);
  if (pdu.length !== 144) fail(`length field ${pdu.length}`);
  const id = pdu.entityID;
  if (id.siteID !== site || id.applicationID !== application || id.entityID !== number)
    fail(`entity ${id.siteID}:${id.applicationID}:${id.entityID}, not ${entity}`);
  if (pdu.exerciseID !== Number(exercise)) fail(`exercise ${pdu.exerciseID}, not ${exercise}`);
  if (pdu.entityType.entityKind !== 1 || pdu.entityType.domain !== 2)
    fail(`entity type ${pdu.entityType.entityKind}/${pdu.entityType.domain}`);
  const marking = String.fromCharCode(...pdu.marking.characters.filter((c) => c !== 0));
  if (pdu.marking.characterSet !== 1 || marking !== expectedMarking)
    fail(`marking '${marking}', not '${expectedMarking}'`);
  if (pdu.forceId !== Number(force)) fail(`force ${pdu.forceId}, not ${force}`);
  if (pdu.deadReckoningParameters.deadReckoningAlgorithm !== 3)
    fail(`dead reckoning ${pdu.deadReckoningParameters.deadReckoningAlgorithm}`);
  const loc = pdu.entityLocation;
  const g = geodetic(loc.x, loc.y, loc.z);
  // Two seconds of a drop: well within 0.01 deg (about 1 km) of the release.
  if (Math.abs(g.lat - Number(lat0)) > 0.01 || Math.abs(g.lon - Number(lon0)) > 0.01)
    fail(`at ${g.lat.toFixed(5)}, ${g.lon.toFixed(5)}, not near the release`);
  if (g.h > Number(h0) + 0.01 || g.h > lastHeight + 1e-6) fail(`height ${g.h} rises`);
  lastHeight = g.h;
  if (pdu.timestamp % 2 !== 0 || pdu.timestamp < lastTime) fail(`timestamp ${pdu.timestamp}`);
  lastTime = pdu.timestamp;
  const o = pdu.entityOrientation;
  if (![o.psi, o.theta, o.phi].every(Number.isFinite)) fail('orientation not finite');
  if (received >= Number(count)) { clearTimeout(timer); finish(); }
});
sock.bind(Number(port), '127.0.0.1', () => console.log('listening'));
