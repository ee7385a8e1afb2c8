// A node:test reporter for scripts/e2e-repeat.sh: one line per test that ends,
// "pass|fail<TAB>file<TAB>test name" (a file that cannot run at all is one failed "test").
import { basename } from 'node:path';

export default async function* tally(source) {
  for await (const { type, data } of source) {
    if (type !== 'test:pass' && type !== 'test:fail') continue;
    if (data.details?.type === 'suite') continue;
    const name = data.name.replace(/[\t\n]/g, ' ');
    yield `${type === 'test:pass' ? 'pass' : 'fail'}\t${data.file ? basename(data.file) : '-'}\t${name}\n`;
  }
}
