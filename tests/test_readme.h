// torquesize tests: the README's examples as expected output. readme_block() finds the output
// block after a command the README shows; assert_prints_readme_block() checks that the command
// printed every line of it. Include after test_main.h.
#ifndef TS_TEST_README_H
#define TS_TEST_README_H

#include <stdio.h>
#include <string.h>

// The README's text after `marker` (a command it shows): the body of the next ``` block that
// is not a shell block, in a static buffer; NULL when absent.
static inline const char* readme_block(const char* marker) {
  static char buf[1 << 16], text[1 << 20];
  char path[512];
  snprintf(path, sizeof path, "%s/README.md", TS_SOURCE_DIR);
  FILE* f = fopen(path, "rb");
  if (!f) return NULL;
  size_t len = fread(text, 1, sizeof text - 1, f);
  fclose(f);
  text[len] = 0;
  const char* p = strstr(text, marker);
  if (p) p = strstr(p, "\n```\n");      // the end of the shell block
  if (p) p = strstr(p + 5, "\n```\n");  // the start of the output block
  const char* e = p ? strstr(p + 5, "\n```") : NULL;
  if (!e) return NULL;
  size_t n = (size_t)(e - (p + 5)) + 1;
  if (n >= sizeof buf) return NULL;
  memcpy(buf, p + 5, n);
  buf[n] = 0;
  return buf;
}

// every line of the README's output block (but those with "...", which stand for lines left
// out) is a whole line of raw (trailing blanks aside), and there are at least min_lines of them
static inline void assert_prints_readme_block(const char* raw, const char* block, int min_lines) {
  assert_non_null(block);
  static char out[1 << 20];
  size_t o = 0;
  out[o++] = '\n';
  for (const char* c = raw; *c && o < sizeof out - 1; c++) {
    if (*c == '\n') {
      while (o > 1 && out[o - 1] == ' ') o--;
    }
    out[o++] = *c;
  }
  out[o] = 0;
  int lines = 0;
  for (const char* l = block; *l;) {
    const char* nl = strchr(l, '\n');
    size_t n = nl ? (size_t)(nl - l) : strlen(l);
    char line[1024];
    if (n + 3 > sizeof line) fail_msg("README line too long");
    snprintf(line, sizeof line, "\n%.*s\n", (int)n, l);
    if (n && !strstr(line, "...")) {
      lines++;
      if (!strstr(out, line)) {
        fail_msg("the README shows a line the command does not print:%s", line);
      }
    }
    l += n + (nl ? 1 : 0);
  }
  assert_true(lines >= min_lines);
}

#endif  // TS_TEST_README_H
