"""A stand-in for Conformant-FF's source release, written here (none of its code):
the same layout (conformant-ff/ with a makefile whose target ff builds the binary,
the scanners lex-fct_pddl.l and lex-ops_pddl.l, the grammars scan-fct_pddl.y and
scan-ops_pddl.y, ff.h) and the same three problems with today's toolchain:

- each scanner defines its own ``yywrap`` as a macro of no arguments, which clashes
  with the declaration modern flex writes (``macro "fct_pddlwrap" passed 1 arguments,
  but takes just 0``) unless ``%option noyywrap`` is set;
- ff.h defines a global, so gcc >= 10 fails at link time without ``-fcommon``;
- the grammars are right-recursive, so bison's parse stack (YYMAXDEPTH, 10,000 by
  default) bounds how many entries a file may have.

Its ``ff`` parses the domain and problem with the generated parsers, then answers the
recipe's two-step check problem as Conformant-FF would (START, PREPARE); without
arguments it prints the limits it was compiled with.

``shim_tools`` writes a ``flex`` and a ``bison`` for machines without them (CI): they
emit the parts of the generated code the problems above depend on — the scanner's
``yywrap`` macro and declaration, the grammar's YYMAXDEPTH default — around the
files' own C code, and a parser that reads its input to the end.
"""

from __future__ import annotations

import io
import pathlib
import sys
import tarfile

MAKEFILE = """# a stand-in for the release's makefile
CC      = gcc
CFLAGS  = -O2 -ansi
LIBS    = -lm

OBJECTS = main.o scan-fct_pddl.tab.o scan-ops_pddl.tab.o

ff: $(OBJECTS)
\t$(CC) -o ff $(OBJECTS) $(CFLAGS) $(LIBS)

.c.o:
\t$(CC) -c $(CFLAGS) $<

scan-fct_pddl.tab.c: scan-fct_pddl.y lex.fct_pddl.c
\tbison -pfct_pddl -bscan-fct_pddl scan-fct_pddl.y

scan-ops_pddl.tab.c: scan-ops_pddl.y lex.ops_pddl.c
\tbison -pops_pddl -bscan-ops_pddl scan-ops_pddl.y

lex.fct_pddl.c: lex-fct_pddl.l
\tflex -Pfct_pddl lex-fct_pddl.l

lex.ops_pddl.c: lex-ops_pddl.l
\tflex -Pops_pddl lex-ops_pddl.l

main.o scan-fct_pddl.tab.o scan-ops_pddl.tab.o: ff.h
"""

HEADER = """/* a stand-in for the release's ff.h */
#ifndef STANDIN_FF_H
#define STANDIN_FF_H
#include <stdio.h>

#define MAX_LENGTH 256
#define MAX_PREDICATES 2000
#define MAX_PLAN_LENGTH 500
#define MAX_UEDGES 110

/* defined here, not declared: every file that includes this one defines it */
int gentries;

int fct_pddlparse(void);
int ops_pddlparse(void);
extern FILE *fct_pddlin;
extern FILE *ops_pddlin;
int fct_pddl_depth(void);
#endif
"""

SCANNER = """%{{
#include "ff.h"

  /* the scanner's end of input: no further files */
#define {p}wrap() 1
%}}

%%
"("            {{ return OPEN_TOK; }}
")"            {{ return CLOSE_TOK; }}
;[^\\n]*        {{ }}
[ \\t\\r\\n]+     {{ }}
[^ \\t\\r\\n();]+  {{ return WORD_TOK; }}
%%
"""

GRAMMAR = """%{{
#include "ff.h"
int {p}lex(void);
void {p}error(const char *msg);
%}}

%token OPEN_TOK CLOSE_TOK WORD_TOK

%%
file : items ;
items : /* empty */ | item items ;
item : WORD_TOK {{ gentries++; }} | OPEN_TOK items CLOSE_TOK {{ gentries++; }} ;
%%

#include "lex.{p}.c"

void {p}error(const char *msg)
{{
  fprintf(stderr, "syntax error: %s\\n", msg);
}}

int {p}_depth(void)
{{
  return YYMAXDEPTH;
}}
"""

MAIN = """#include <string.h>
#include "ff.h"

static int parse(const char *path, FILE **in, int (*parser)(void))
{
  *in = fopen(path, "r");
  if (*in == NULL || parser() != 0) {
    printf("\\ncannot parse %s\\n", path);
    return 0;
  }
  return 1;
}

int main(int argc, char *argv[])
{
  const char *ops = NULL, *fct = NULL;
  int i;
  for (i = 1; i + 1 < argc; i++) {
    if (strcmp(argv[i], "-o") == 0) ops = argv[++i];
    else if (strcmp(argv[i], "-f") == 0) fct = argv[++i];
  }
  if (ops == NULL || fct == NULL) {
    printf("MAX_PREDICATES=%d MAX_PLAN_LENGTH=%d MAX_UEDGES=%d YYMAXDEPTH=%d\\n",
           MAX_PREDICATES, MAX_PLAN_LENGTH, MAX_UEDGES, fct_pddl_depth());
    return 0;
  }
  if (!parse(ops, &ops_pddlin, ops_pddlparse) || !parse(fct, &fct_pddlin, fct_pddlparse)) return 1;
  printf("\\nff: found legal plan as follows\\n\\nstep    0: START\\n        1: PREPARE\\n\\n");
  printf("statistics: %d entries parsed\\n", gentries);
  return 0;
}
"""


def release_files() -> dict:
    files = {"makefile": MAKEFILE, "ff.h": HEADER, "main.c": MAIN}
    for kind in ("fct", "ops"):
        files[f"lex-{kind}_pddl.l"] = SCANNER.format(p=f"{kind}_pddl")
        files[f"scan-{kind}_pddl.y"] = GRAMMAR.format(p=f"{kind}_pddl")
    return files


def write_release(folder: pathlib.Path, top: str = "conformant-ff", drop: tuple = ()) -> pathlib.Path:
    """The stand-in as ``folder/top/``, without the files named in ``drop``."""
    root = folder / top
    root.mkdir(parents=True)
    for name, text in release_files().items():
        if name not in drop:
            (root / name).write_text(text)
    return root


def tarball(folder: pathlib.Path, name: str = "conformant-ff.tgz", **kw) -> pathlib.Path:
    src = write_release(folder / "src", **kw)
    path = folder / name
    with tarfile.open(path, "w:gz") as tar:
        tar.add(src, arcname=src.name)
    return path


def tarball_with(folder: pathlib.Path, members: dict, name: str = "odd.tgz") -> pathlib.Path:
    """A tarball of exactly ``members`` (name -> text; a value None: a symlink to /etc/passwd)."""
    path = folder / name
    with tarfile.open(path, "w:gz") as tar:
        for member, text in members.items():
            info = tarfile.TarInfo(member)
            if text is None:
                info.type, info.linkname = tarfile.SYMTYPE, "/etc/passwd"
                tar.addfile(info)
            else:
                data = text.encode()
                info.size = len(data)
                tar.addfile(info, io.BytesIO(data))
    return path


SHIM_FLEX = r'''#!PYTHON
"""flex -PPREFIX FILE.l -> lex.PREFIX.c: the parts of flex 2.6's output the release trips over."""
import re, sys
prefix = next(a[2:] for a in sys.argv[1:] if a.startswith("-P"))
source = next(a for a in sys.argv[1:] if a.endswith(".l"))
text = open(source).read()
noyywrap = re.search(r"^%option\b.*\bnoyywrap\b", text, re.M) is not None
user = "\n".join(re.findall(r"^%\{(.*?)^%\}", text, re.M | re.S))
out = ["#define yywrap %swrap" % prefix]
if noyywrap:
    out.append("#define %swrap() (1)" % prefix)
out.append(user)
if not noyywrap:
    out.append("int yywrap (void);")  # flex declares it after the user's code
out.append("FILE *%sin;" % prefix)
out.append("int %slex(void) { while (getc(%sin) != EOF) ; return 0; }" % (prefix, prefix))
open("lex.%s.c" % prefix, "w").write("\n".join(out) + "\n")
'''

SHIM_BISON = r'''#!PYTHON
"""bison -pPREFIX -bBASE FILE.y -> BASE.tab.c: prologue, YYMAXDEPTH's default, a parser, epilogue."""
import re, sys
prefix = next(a[2:] for a in sys.argv[1:] if a.startswith("-p"))
base = next(a[2:] for a in sys.argv[1:] if a.startswith("-b"))
source = next(a for a in sys.argv[1:] if a.endswith(".y"))
text = open(source).read()
prologue = re.search(r"^%\{(.*?)^%\}", text, re.M | re.S).group(1)
epilogue = text.split("\n%%", 2)[2]
tokens = re.search(r"^%token (.*)$", text, re.M).group(1).split()
out = [prologue, "#ifndef YYMAXDEPTH\n# define YYMAXDEPTH 10000\n#endif"]
out += ["#define %s %d" % (t, 258 + i) for i, t in enumerate(tokens)]
out.append("int %sparse(void) { while (%slex() != 0) ; return 0; }" % (prefix, prefix))
out.append(epilogue)
open(base + ".tab.c", "w").write("\n".join(out) + "\n")
'''


def shim_tools(folder: pathlib.Path) -> pathlib.Path:
    """A folder with the ``flex`` and ``bison`` shims, to put first on PATH."""
    folder.mkdir(parents=True, exist_ok=True)
    for name, text in (("flex", SHIM_FLEX), ("bison", SHIM_BISON)):
        path = folder / name
        path.write_text(text.replace("PYTHON", sys.executable, 1))
        path.chmod(0o755)
    return folder
