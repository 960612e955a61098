// Reads a JUnit XML report the way CI test reporters do and prints it as JSON (junit2json's reading).
// First checks it against the JUnit schema that Jenkins' xUnit and GitLab follow (junit-10.xsd): which
// elements may hold which, the required attributes, the time format, and that the counts match the
// testcases. Exit status 1, naming the rule broken, when the file is not such a report.
import { readFileSync } from 'node:fs';
import { XMLParser, XMLValidator } from 'fast-xml-parser';
import { parse } from 'junit2json';

const file = process.argv[2];
const xml = readFileSync(file, 'utf8');
const problems = [];

const wellFormed = XMLValidator.validate(xml);
if (wellFormed !== true) {
  console.error(`${file}: not well-formed XML: ${wellFormed.err.msg} (line ${wellFormed.err.line})`);
  process.exit(1);
}

// The schema: for each element, its allowed children, its attributes (true = required).
const rerun = { children: ['stackTrace', 'system-out', 'system-err'], attributes: { message: false, type: true } };
const text = { children: [], attributes: {} };
const result = { children: [], attributes: { type: false, message: false } };
const schema = {
  testsuites: { children: ['testsuite'], attributes: { name: false, time: false, tests: false, failures: false, errors: false } },
  testsuite: {
    children: ['testsuite', 'properties', 'testcase', 'system-out', 'system-err'],
    attributes: {
      name: true, tests: true, failures: true, errors: true, group: false, time: false, skipped: false,
      timestamp: false, hostname: false, id: false, package: false, file: false, log: false, url: false,
    },
  },
  properties: { children: ['property'], attributes: {} },
  property: { children: [], attributes: { name: true, value: true } },
  testcase: {
    children: ['skipped', 'error', 'failure', 'rerunFailure', 'rerunError', 'flakyFailure', 'flakyError', 'system-out', 'system-err'],
    attributes: { name: true, time: false, classname: false, group: false },
  },
  failure: result, error: result, skipped: result,
  rerunFailure: rerun, rerunError: rerun, flakyFailure: rerun, flakyError: rerun,
  'system-out': text, 'system-err': text, stackTrace: text,
};
const surefireTime = /^(([0-9]{0,3},)*[0-9]{3}|[0-9]{0,3})*(\.[0-9]*)?$/;

const tree = new XMLParser({ preserveOrder: true, ignoreAttributes: false, attributeNamePrefix: '' }).parse(xml);
function check(node, path) {
  const name = Object.keys(node).find((k) => k !== ':@');
  const rule = schema[name];
  if (!rule) return problems.push(`${path}: <${name}> is not a JUnit element`);
  const attributes = node[':@'] ?? {};
  for (const [attribute, required] of Object.entries(rule.attributes))
    if (required && !(attribute in attributes)) problems.push(`${path}: <${name}> lacks the required attribute ${attribute}`);
  for (const attribute of Object.keys(attributes))
    if (!(attribute in rule.attributes)) problems.push(`${path}: <${name}> has no attribute ${attribute} in the schema`);
  if ((name === 'testsuite' || name === 'testsuites') && 'time' in attributes && !surefireTime.test(attributes.time))
    problems.push(`${path}: time="${attributes.time}" is not a JUnit time`);
  let i = 0;
  for (const child of node[name]) {
    const childName = Object.keys(child).find((k) => k !== ':@');
    if (childName === '#text') {
      if (rule.children.length && child['#text'].toString().trim() && name !== 'failure' && name !== 'error')
        problems.push(`${path}: <${name}> holds text`);
      continue;
    }
    if (rule === text) return problems.push(`${path}: <${name}> holds an element`);
    if (!rule.children.includes(childName) && rule !== result) problems.push(`${path}: <${childName}> may not be inside <${name}>`);
    else check(child, `${path}/${childName}[${i++}]`);
  }
}
const roots = tree.filter((n) => !('?xml' in n));
if (roots.length !== 1) problems.push(`expected one root element, found ${roots.length}`);
else check(roots[0], Object.keys(roots[0]).find((k) => k !== ':@'));

const report = await parse(xml);
for (const suite of report.testsuite ?? [report]) {
  const cases = suite.testcase ?? [];
  const count = (kind) => cases.filter((c) => c[kind]).length;
  if (Number(suite.tests) !== cases.length) problems.push(`testsuite ${suite.name}: tests=${suite.tests} but ${cases.length} testcases`);
  if (Number(suite.failures) !== count('failure')) problems.push(`testsuite ${suite.name}: failures=${suite.failures} but ${count('failure')} failed`);
  if (Number(suite.errors) !== count('error')) problems.push(`testsuite ${suite.name}: errors=${suite.errors} but ${count('error')} in error`);
}

if (problems.length) {
  for (const p of problems) console.error(`${file}: ${p}`);
  process.exit(1);
}
console.log(JSON.stringify(report));
