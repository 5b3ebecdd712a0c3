// node extract.mjs TOPOJSON OBJECT NAME OUT.geojson
// Writes the feature named NAME (its "name" property) of a TopoJSON object as a GeoJSON
// FeatureCollection, with topojson-client's feature(): lon/lat in degrees, rings closed.
import {readFileSync, writeFileSync} from 'fs';
import {feature} from 'topojson-client';

const [file, object, name, out] = process.argv.slice(2);
const topology = JSON.parse(readFileSync(file));
const found = feature(topology, topology.objects[object]).features.filter(
    (f) => f.properties && f.properties.name === name);
if (found.length !== 1) {
  console.error(`${file}: ${found.length} features named '${name}' in '${object}'`);
  process.exit(1);
}
const rounded = (ring) => ring.map(([x, y]) => [+x.toFixed(6), +y.toFixed(6)]);
const geometry = found[0].geometry;
geometry.coordinates = geometry.type === 'Polygon'
    ? geometry.coordinates.map(rounded)
    : geometry.coordinates.map((polygon) => polygon.map(rounded));
writeFileSync(out, JSON.stringify({
  type: 'FeatureCollection',
  features: [{type: 'Feature', properties: {name, source: `${file.split('/').slice(-2).join('/')}`},
              geometry}],
}) + '\n');
