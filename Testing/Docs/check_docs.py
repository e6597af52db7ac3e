#!/usr/bin/env python3
"""Checks that the README and the Documentation pages say what the code does (label docs).

Every fenced code block of the pages (below) is checked by its language:

  cpp     compiled into one program and run (`cxx-harness` writes its source; the
          test vtkHatching-DocsCxx builds and runs it, see RunDocsCxx.cmake)
  python  run, one interpreter per block (`python`)
  sh      each command checked, not run (`shell`): repository paths exist, a
          script's options are in the script, quickstart.sh's command and variables
          are its own, vtkhatch's options are in its source, ctest labels exist,
          cmake -D variables are the project's
  other   must be marked

A block preceded by `<!-- copy of: <path> -->` must be a copy of lines of that file, in
order (`copies`); `<!-- not run: <reason> -->` skips a block and must give a reason.
`links`: every relative link and image exists, and a #anchor names a heading.
`layout`: the README's Layout table names folders that exist, and the folders it names
inside them (`Cxx/Gallery`, `glsl/`) exist too; every top-level folder has a row.

The pages are README.md and every other Markdown file of the repository (the topic
pages of Documentation/ and its subfolders, the READMEs of source folders).

    check_docs.py links|copies|shell|python|cxx-harness|layout --source <repository> [options]
"""
import argparse
import glob
import os
import re
import shlex
import subprocess
import sys
import tempfile

FENCE = re.compile(r"^(\s*)(`{3,})\s*([\w+-]*)\s*$")
MARKER = re.compile(r"^\s*<!--\s*(copy of|not run)\s*:\s*(.*?)\s*-->\s*$")


class Block:
    def __init__(self, page, line, language, text, marker):
        self.page = page  # path relative to the repository
        self.line = line  # line number of the first line of code (1-based)
        self.language = language
        self.text = text
        self.marker = marker  # None, ("copy of", path) or ("not run", reason)

    def where(self):
        return "%s:%d" % (self.page, self.line)


def pages(source):
    """README.md, then every other Markdown page of the repository (the topic pages of
    Documentation/ and their subfolders, the READMEs of the source folders), build
    folders left out."""
    found = [os.path.join(source, "README.md")]
    found += sorted(p for p in source_files(source, ("*.md",)) if p not in found)
    return [p for p in found if os.path.isfile(p)]


def blocks(source):
    """The fenced code blocks of every page, in order."""
    out = []
    for path in pages(source):
        rel = os.path.relpath(path, source)
        lines = open(path, encoding="utf-8").read().split("\n")
        i = 0
        marker = None
        while i < len(lines):
            m = MARKER.match(lines[i])
            if m:
                marker = (m.group(1), m.group(2))
                i += 1
                continue
            f = FENCE.match(lines[i])
            if f:
                fence = f.group(2)
                language = f.group(3).lower()
                start = i + 1
                j = start
                while j < len(lines) and not lines[j].strip().startswith(fence):
                    j += 1
                indent = len(f.group(1))
                text = "\n".join(line[indent:] if line[:indent].strip() == "" else line
                                 for line in lines[start:j])
                out.append(Block(rel, start + 1, language, text, marker))
                marker = None
                i = j + 1
                continue
            if lines[i].strip():
                marker = None  # a marker applies to the block right after it
            i += 1
    return out


def checked(source, language):
    """Blocks of a language that are neither copies nor marked not run."""
    return [b for b in blocks(source) if b.language in language and b.marker is None]


# ---------------------------------------------------------------- links

def slug(heading):
    """GitHub's anchor for a heading."""
    text = re.sub(r"[`*_]|\[|\]\([^)]*\)", "", heading.strip().lower())
    text = re.sub(r"[^\w\- ]", "", text)
    return text.replace(" ", "-")


def anchors(path):
    names = set()
    in_code = False
    for line in open(path, encoding="utf-8"):
        if FENCE.match(line):
            in_code = not in_code
        elif not in_code and line.startswith("#"):
            names.add(slug(line.lstrip("#")))
    return names


def check_links(source):
    failures = []
    link = re.compile(r"!?\[[^\]]*\]\(([^)\s]+)(?:\s+\"[^\"]*\")?\)")
    for path in pages(source):
        rel = os.path.relpath(path, source)
        in_code = False
        for number, line in enumerate(open(path, encoding="utf-8"), 1):
            if FENCE.match(line):
                in_code = not in_code
            if in_code:
                continue
            for m in link.finditer(re.sub(r"`[^`]*`", "", line)):
                target = m.group(1)
                if re.match(r"^[a-z]+:", target):
                    continue  # http:, https:, mailto:
                file, _, anchor = target.partition("#")
                resolved = os.path.normpath(os.path.join(os.path.dirname(path), file)) if file else path
                if not os.path.exists(resolved):
                    failures.append("%s:%d: %s does not exist" % (rel, number, target))
                elif anchor and resolved.endswith(".md") and anchor not in anchors(resolved):
                    failures.append("%s:%d: %s has no heading #%s" % (rel, number, file or rel, anchor))
    return failures, "links"


# ---------------------------------------------------------------- layout

def check_layout(source):
    """The README's Layout section: a table of | `folder/` | holds |."""
    failures = []
    readme = os.path.join(source, "README.md")
    lines = open(readme, encoding="utf-8").read().split("\n")
    try:
        start = next(i for i, line in enumerate(lines) if re.match(r"^##\s+Layout\s*$", line))
    except StopIteration:
        return ["README.md: no ## Layout section"], "layout"
    rows = []
    for number in range(start + 1, len(lines)):
        line = lines[number]
        if line.startswith("#"):
            break
        cells = [c.strip() for c in line.strip().strip("|").split("|")] if line.startswith("|") else []
        m = re.match(r"^`([^`]+)`$", cells[0]) if cells else None
        if m:
            rows.append((number + 1, m.group(1).rstrip("/"), " | ".join(cells[1:])))
    if not rows:
        return ["README.md:%d: the Layout section has no table of folders" % (start + 1)], "layout"
    listed = set()
    count = 0
    for number, folder, holds in rows:
        count += 1
        listed.add(folder.split("/")[0])
        if not os.path.isdir(os.path.join(source, folder)):
            failures.append("README.md:%d: Layout lists %s/, which is not a folder" % (number, folder))
            continue
        # the folders named inside it: `Cxx/Gallery`, `glsl/`
        for name in re.findall(r"`([^`\s<>*:]+)`", re.sub(r"\(([^()]*)\)", r" \1 ", holds)):
            if "/" not in name:
                continue
            count += 1
            if not os.path.exists(os.path.join(source, folder, name.rstrip("/"))):
                failures.append("README.md:%d: Layout names %s in %s/, which does not exist" %
                                (number, name, folder))
    for name in sorted(os.listdir(source)):
        path = os.path.join(source, name)
        if os.path.isdir(path) and not name.startswith((".", "build")) and name not in listed \
                and not os.path.exists(os.path.join(path, "CMakeCache.txt")):
            failures.append("README.md:%d: the top-level folder %s/ has no row in Layout" % (start + 1, name))
    return failures, "%d folders" % count


# ---------------------------------------------------------------- copies and marks

def check_copies(source):
    failures = []
    count = 0
    for b in blocks(source):
        if b.marker is None:
            if b.language not in ("cpp", "python", "sh"):
                failures.append("%s: a %s block is neither checked nor marked (<!-- copy of: path --> "
                                "or <!-- not run: reason -->)" % (b.where(), b.language or "plain"))
            continue
        kind, value = b.marker
        if kind == "not run":
            if not value:
                failures.append("%s: <!-- not run: --> gives no reason" % b.where())
            continue
        count += 1
        file = os.path.join(source, value)
        if not os.path.isfile(file):
            failures.append("%s: copy of %s, which does not exist" % (b.where(), value))
            continue
        have = [line.strip() for line in open(file, encoding="utf-8")]
        k = 0
        for offset, line in enumerate(b.text.split("\n")):
            want = line.strip()
            if not want:
                continue
            while k < len(have) and have[k] != want:
                k += 1
            if k == len(have):
                failures.append("%s:%d: not in %s (in this order): %s" % (b.page, b.line + offset, value, want))
                break
            k += 1
    return failures, "%d copies" % count


# ---------------------------------------------------------------- sh

def repository_names(source):
    return set(n for n in os.listdir(source) if n != ".git")


def source_files(source, patterns):
    """Files of the repository matching fnmatch patterns, build folders left out."""
    import fnmatch
    for root, dirs, files in os.walk(source):
        dirs[:] = [d for d in dirs if d != ".git" and not d.startswith("build")
                   and not os.path.exists(os.path.join(root, d, "CMakeCache.txt"))]
        for name in files:
            if any(fnmatch.fnmatch(name, p) for p in patterns):
                yield os.path.join(root, name)


def labels(source):
    found = set()
    for path in source_files(source, ("*.cmake", "CMakeLists.txt")):
        text = open(path, encoding="utf-8", errors="replace").read()
        found.update(re.findall(r"vtkhatching_add_tests\(\s*(\w+)", text))
        found.update(re.findall(r"\bLABELS\s+\"?([A-Za-z]\w*)", text))
    return found


def cmake_text(source):
    return "\n".join(open(path, encoding="utf-8", errors="replace").read()
                     for path in source_files(source, ("CMakeLists.txt", "*.cmake", "*.cmake.in")))


def commands(text):
    """Simple commands of a shell block: lists of words, split at && || | ; ( )."""
    joined = re.sub(r"\\\n", " ", text)
    out = []
    for line in joined.split("\n"):
        lexer = shlex.shlex(line, posix=True, punctuation_chars=True)
        lexer.whitespace_split = True
        words = []
        try:
            for token in lexer:
                if token and all(c in "();<>|&" for c in token):
                    if words:
                        out.append(words)
                    words = []
                else:
                    words.append(token)
        except ValueError as error:
            out.append(["<unparsable: %s>" % error])
        if words:
            out.append(words)
    return out


def check_shell(source, build):
    failures = []
    top = repository_names(source)
    known_labels = labels(source)
    cmake_words = None
    # the command line's options, wherever its source lives
    vtkhatch_source = "".join(open(p, encoding="utf-8").read()
                              for p in source_files(source, ("vtkhatch*.cxx",)))
    count = 0

    def repository_path(word):
        """The file a word names in the repository or the build folder, else None."""
        if re.search(r"[$<>*~]", word) or word.startswith(("/", "-")) or "/" not in word:
            return None
        path = word[2:] if word.startswith("./") else word
        first = path.split("/")[0]
        if first == "build":
            return os.path.join(build, path[len("build/"):]) if build else None
        if first in top:
            return os.path.join(source, path)
        return None

    for b in checked(source, ("sh", "bash")):
        for words in commands(b.text):
            count += 1
            where = b.where()
            if words[0].startswith("<unparsable"):
                failures.append("%s: %s" % (where, words[0]))
                continue
            env = []
            script = None
            for i, word in enumerate(words):
                value = word
                if re.match(r"^[A-Za-z_]\w*=", word):
                    if script is None:
                        env.append(word.split("=")[0])
                    value = word.split("=", 1)[1]
                elif word.startswith("-") and "=" in word:
                    value = word.split("=", 1)[1]
                path = repository_path(value)
                if path is not None and not os.path.exists(path):
                    failures.append("%s: %s does not exist" % (where, value))
                    continue
                if path is not None and script is None and path.endswith((".sh", ".py")) and value == word:
                    script = (path, i)
            # a repository script: its options, its command, its variables
            if script:
                path, at = script
                text = open(path, encoding="utf-8").read()
                name = os.path.basename(path)
                rest = words[at + 1:]
                for word in rest:
                    if word.startswith("--"):
                        option = word.split("=")[0]
                        if not re.search(r"(?<![\w-])%s(?![\w-])" % re.escape(option), text):
                            failures.append("%s: %s has no option %s" % (where, name, option))
                for var in env:
                    if var not in ("PYTHONPATH", "LD_PRELOAD", "DISPLAY") and \
                            not re.search(r"\b%s\b" % re.escape(var), text):
                        failures.append("%s: %s does not read %s" % (where, name, var))
                if name == "quickstart.sh":
                    positional = [w for w in rest if not w.startswith("-")]
                    cases = re.findall(r"^\s*([\w| -]+)\)", text, re.M)
                    commands_ = set(c.strip() for case in cases for c in case.split("|"))
                    if not positional or positional[0] not in commands_:
                        failures.append("%s: quickstart.sh has no command %s" %
                                        (where, positional[0] if positional else "(none)"))
            for i, word in enumerate(words):
                base = os.path.basename(word)
                if base == "vtkhatch":
                    for option in words[i + 1:]:
                        if option.startswith("--") and '"%s"' % option.split("=")[0] not in vtkhatch_source:
                            failures.append("%s: vtkhatch has no option %s" % (where, option))
                if base == "ctest":
                    for k, option in enumerate(words[i + 1:-1], i + 1):
                        if option in ("-L", "--label-regex", "-LE", "--label-exclude"):
                            if words[k + 1] not in known_labels:
                                failures.append("%s: no test label %s" % (where, words[k + 1]))
                if base == "cmake":
                    for option in words[i + 1:]:
                        m = re.match(r"^-D(\w+)", option)
                        if m and not m.group(1).startswith("CMAKE_"):
                            if cmake_words is None:
                                cmake_words = cmake_text(source)
                            if not re.search(r"\b%s\b" % m.group(1), cmake_words):
                                failures.append("%s: no CMake variable %s in the project" % (where, m.group(1)))
    return failures, "%d commands" % count


# ---------------------------------------------------------------- python

EPILOGUE = """
# -- check_docs.py: draw what the block made, if it made an actor
if "actor" in dir():
    from vtkmodules.vtkRenderingCore import vtkRenderer as _Renderer, vtkRenderWindow as _Window
    import vtkmodules.vtkRenderingOpenGL2  # noqa: F401
    _renderer = _Renderer()
    _renderer.AddActor(actor)
    _window = _Window()
    _window.SetOffScreenRendering(1)
    _window.SetMultiSamples(0)
    _window.SetSize(64, 64)
    _window.AddRenderer(_renderer)
    _window.Render()
"""


def check_python(source, python):
    failures = []
    found = checked(source, ("python",))
    for b in found:
        with tempfile.NamedTemporaryFile("w", suffix=".py", delete=False) as f:
            # the block's lines keep their numbers in the page
            f.write("\n" * (b.line - 1) + b.text + "\n" + EPILOGUE)
            name = f.name
        try:
            run = subprocess.run([python, name], capture_output=True, text=True, timeout=300)
        finally:
            os.unlink(name)
        output = (run.stdout + run.stderr).replace(name, b.page)
        print("%s: exit %d" % (b.where(), run.returncode))
        if run.returncode != 0 or "ERROR:" in output:
            failures.append("%s: the block failed (exit %d):\n%s" % (b.where(), run.returncode, output))
    return failures, "%d python blocks" % len(found)


# ---------------------------------------------------------------- C++

HARNESS_HEAD = """// Generated by Testing/Docs/check_docs.py from the C++ blocks of the README and of
// the other pages: each block is the body of one function, run in a fresh scene.
"""

HARNESS_SCENE = r"""
namespace
{
/// What a documentation block may use: a window, a renderer, a hatching mapper on a
/// surface with texture coordinates and data arrays, a texture and a writer.
struct Scene
{
  vtkNew<vtkRenderWindow> window;
  vtkNew<vtkRenderer> renderer;
  vtkNew<vtkHatchingPolyDataMapper> mapper;
  vtkNew<vtkTrivialProducer> surface;
  vtkNew<vtkTexture> texture;
  vtkNew<vtkPNGWriter> writer;
  vtkNew<vtkActor> actor;

  Scene()
  {
    // a torus: texture coordinates, normals and well-defined principal directions
    vtkNew<vtkParametricTorus> torus;
    torus->SetRingRadius(1.0);
    torus->SetCrossSectionRadius(0.4);
    vtkNew<vtkParametricFunctionSource> source;
    source->SetParametricFunction(torus);
    source->SetUResolution(48);
    source->SetVResolution(24);
    source->GenerateTextureCoordinatesOn();
    source->Update();
    vtkNew<vtkPolyData> data;
    data->DeepCopy(source->GetOutput());
    // the arrays the blocks name: point arrays in [0, 100] or [0, 1], a material id per cell
    const char* const names[] = { "Temperature", "Concentration", "Detail" };
    const double scales[] = { 100.0, 100.0, 1.0 };
    for (int a = 0; a < 3; ++a)
    {
      vtkNew<vtkFloatArray> values;
      values->SetName(names[a]);
      for (vtkIdType i = 0; i < data->GetNumberOfPoints(); ++i)
      {
        values->InsertNextValue(
          static_cast<float>(scales[a] * (0.5 + 0.5 * data->GetPoint(i)[0] / 1.4)));
      }
      data->GetPointData()->AddArray(values);
    }
    vtkNew<vtkIntArray> material;
    material->SetName("material");
    for (vtkIdType i = 0; i < data->GetNumberOfCells(); ++i)
    {
      material->InsertNextValue(static_cast<int>(1 + i % 7));
    }
    data->GetCellData()->AddArray(material);
    this->surface->SetOutput(data);

    vtkNew<vtkImageData> image;
    image->SetDimensions(8, 8, 1);
    image->AllocateScalars(VTK_UNSIGNED_CHAR, 1);
    for (int i = 0; i < 64; ++i)
    {
      static_cast<unsigned char*>(image->GetScalarPointer())[i] = static_cast<unsigned char>(4 * i);
    }
    this->texture->SetInputData(image);

    this->mapper->SetInputConnection(this->surface->GetOutputPort());
    this->actor->SetMapper(this->mapper);
    this->renderer->AddActor(this->actor);
    this->renderer->SetBackground(1, 1, 1);
    this->window->SetOffScreenRendering(1);
    this->window->SetMultiSamples(0);
    this->window->SetSize(96, 96);
    this->window->AddRenderer(this->renderer);
  }
};
}
"""

VTK_HEADERS = """vtkActor vtkCamera vtkCellData vtkFloatArray vtkImageData vtkIntArray vtkNew
vtkParametricFunctionSource vtkParametricTorus vtkPiecewiseFunction vtkPNGWriter vtkPointData
vtkPolyData vtkPolyDataNormals vtkProperty vtkRenderWindow vtkRenderer vtkSmartPointer
vtkTexture vtkTexturedSphereSource vtkTrivialProducer""".split()


def public_classes(source):
    """The module's installed classes (`set(classes ...)` of Module/CMakeLists.txt): what
    a user's program can include. Private headers may need what only the module builds
    with (Eigen, GLM)."""
    text = open(os.path.join(source, "Module", "CMakeLists.txt"), encoding="utf-8").read()
    m = re.search(r"^set\(classes\s+([^)]*)\)", text, re.M)
    if not m:
        raise SystemExit("check_docs: no set(classes ...) in Module/CMakeLists.txt")
    return sorted(re.findall(r"\w+", re.sub(r"#[^\n]*", "", m.group(1))))


def cxx_harness(source, output):
    found = checked(source, ("cpp", "c++", "cxx"))
    modules = [name + ".h" for name in public_classes(source)]
    includes = ['#include "%s"' % h for h in modules] + ['#include "%s.h"' % h for h in VTK_HEADERS]
    includes += ["#include <cstdlib>", "#include <iostream>"]
    functions = []
    for n, b in enumerate(found):
        body = []
        for line in b.text.split("\n"):
            if line.strip().startswith("#include"):
                includes.append(line.strip())
                body.append("")  # keeps the line numbers
            else:
                body.append(line)
        page = b.page.replace("\\", "/")
        functions.append(
            "void Block%d(Scene& harnessScene)\n{\n"
            "  vtkRenderWindow* window = harnessScene.window;\n"
            "  vtkRenderer* renderer = harnessScene.renderer;\n"
            "  vtkHatchingPolyDataMapper* mapper = harnessScene.mapper;\n"
            "  vtkAlgorithm* surface = harnessScene.surface;\n"
            "  vtkTexture* texture = harnessScene.texture;\n"
            "  vtkPNGWriter* writer = harnessScene.writer;\n"
            "  (void)window; (void)renderer; (void)mapper; (void)surface; (void)texture; (void)writer;\n"
            "  {\n#line %d \"%s\"\n%s\n"
            "    // a frame drawn while the block's objects live, as in a program\n"
            "    harnessScene.window->Render();\n  }\n}\n" % (n, b.line, page, "\n".join(body)))
    calls = []
    for n, b in enumerate(found):
        calls.append(
            '  {\n    std::cerr << "docs: %s" << std::endl;\n    Scene scene;\n'
            "    Block%d(scene);\n  }\n" % (b.where(), n))
    seen = set()
    unique = [i for i in includes if not (i in seen or seen.add(i))]
    text = HARNESS_HEAD + "\n".join(unique) + "\n" + HARNESS_SCENE + "\nnamespace\n{\n" + \
        "\n".join(functions) + "}\n\nint main()\n{\n" + "".join(calls) + \
        '  std::cerr << "docs: %d C++ blocks ran" << std::endl;\n  return EXIT_SUCCESS;\n}\n' % len(found)
    os.makedirs(os.path.dirname(os.path.abspath(output)), exist_ok=True)
    old = open(output).read() if os.path.exists(output) else None
    if old != text:
        with open(output, "w") as f:
            f.write(text)
    return [], "%d C++ blocks into %s" % (len(found), output)


def main(argv):
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("what", choices=("links", "copies", "shell", "python", "cxx-harness", "layout"))
    parser.add_argument("--source", required=True, help="the repository")
    parser.add_argument("--build", help="the build folder (for build/... paths)")
    parser.add_argument("--python", default=sys.executable, help="interpreter for python blocks")
    parser.add_argument("--output", help="cxx-harness: the C++ file to write")
    args = parser.parse_args(argv[1:])
    source = os.path.abspath(args.source)
    if args.what == "links":
        failures, what = check_links(source)
    elif args.what == "copies":
        failures, what = check_copies(source)
    elif args.what == "shell":
        failures, what = check_shell(source, os.path.abspath(args.build) if args.build else None)
    elif args.what == "layout":
        failures, what = check_layout(source)
    elif args.what == "python":
        failures, what = check_python(source, args.python)
    else:
        failures, what = cxx_harness(source, args.output)
    for failure in failures:
        print("FAIL " + failure)
    print("check_docs %s: %s, %d failures" % (args.what, what, len(failures)))
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
