#!/usr/bin/python3
"""Self-test of .ci/check-sizes on hand-made C++ snippets: what it takes for a function, where
it puts the name and the length, and what it must not be confused by."""

import importlib.machinery
import importlib.util
import subprocess
import sys
import tempfile
import unittest
from pathlib import Path

SCRIPT = Path(__file__).resolve().parents[2] / ".ci" / "check-sizes"
loader = importlib.machinery.SourceFileLoader("check_sizes", str(SCRIPT))
spec = importlib.util.spec_from_loader("check_sizes", loader)
check_sizes = importlib.util.module_from_spec(spec)
loader.exec_module(check_sizes)


def body(lines):
    """`lines` statement lines."""
    return "".join(f"  x += {i};\n" for i in range(lines))


def functions(text):
    return [(name, line, length) for name, line, length in check_sizes.functions_of(text)]


class FunctionsFound(unittest.TestCase):
    def test_free_function_length_counts_brace_lines(self):
        self.assertEqual(functions("int f(int x) {\n" + body(3) + "}\n"), [("f", 1, 5)])

    def test_one_line_function(self):
        self.assertEqual(functions("inline int one() { return 1; }\n"), [("one", 1, 1)])

    def test_namespace_class_struct_enum_are_not_functions(self):
        text = ("namespace a::b {\nnamespace {\nenum class E : int { A, B };\n"
                "struct S {\n  int x{0};\n  int get() const { return x; }\n};\n"
                "class C : public S {\n public:\n  C() = default;\n  void set(int v) noexcept {\n    x = v;\n  }\n"
                " private:\n  int y = 1;\n};\n}  // namespace\n}  // namespace a::b\n")
        self.assertEqual(functions(text), [("get", 6, 1), ("set", 11, 3)])

    def test_qualified_names_operators_destructors(self):
        text = ("void Foo::bar() const {}\nFoo::~Foo() {}\nbool operator==(const A& a, const A& b) { return true; }\n"
                "int Foo::operator()(int x) const { return x; }\nFoo::operator bool() const { return ok_; }\n"
                "template <typename T>\nstd::vector<T> Box<T>::items() const {\n  return {};\n}\n"
                "Foo& Foo::operator=(const Foo& other) { return *this; }\n")
        self.assertEqual([n for n, _, _ in functions(text)],
                         ["Foo::bar", "Foo::~Foo", "operator==", "Foo::operator()", "Foo::operator bool",
                          "Box<T>::items", "Foo::operator="])

    def test_constructor_initializer_list_with_braces(self):
        text = "Foo::Foo(int a, int b)\n    : Base{a}, x_(a), y_{b, 2}, z_(std::max(a, b)) {\n  run();\n}\n"
        self.assertEqual(functions(text), [("Foo::Foo", 1, 3)])

    def test_qualifiers_trailing_return_requires(self):
        text = ("auto f(int x) -> std::vector<int> {\n  return {x};\n}\n"
                "void g() noexcept(noexcept(h())) {\n}\n"
                "template <typename T>\n  requires std::integral<T>\nT k(T t) requires(sizeof(T) > 1) {\n  return t;\n}\n"
                "struct D : B {\n  int v() const& override final { return 1; }\n};\n")
        self.assertEqual([n for n, _, _ in functions(text)], ["f", "g", "k", "v"])

    def test_lambdas_count_as_part_of_their_function(self):
        text = ("void f() {\n  auto g = [&](int a) {\n    return a;\n  };\n  std::sort(v.begin(), v.end(), [](int a, int b) { return a < b; });\n"
                "  struct Local {\n    void m() {}\n  };\n}\n")
        self.assertEqual(functions(text), [("f", 1, 9)])

    def test_namespace_level_lambdas_are_functions(self):
        text = ("const auto kSquare = [](double x) {\n  return x * x;\n};\n"
                "const std::map<std::string, Fn> kCommands = {\n  {\"run\", [](Args a) -> int {\n    return run(a);\n  }},\n"
                "  {\"info\", &info},\n};\nint table[] = {1, 2, 3};\n")
        self.assertEqual(functions(text), [("kSquare", 1, 3), ("lambda in kCommands", 5, 3)])

    def test_comments_strings_and_literals_do_not_count_braces(self):
        text = ('// void commented() {\n/* int f() { */\nvoid f() {\n  const char* s = "}{ \\" }";\n  char c = \'}\';\n'
                "  char q = '\\'';\n  int n = 1'000'000;\n  auto r = R\"x(}\" ) } )x\";\n  auto u = u8\"{\";\n}\n"
                "#define OPEN {\nint g() { return 0; }\n")
        self.assertEqual(functions(text), [("f", 3, 8), ("g", 12, 1)])

    def test_class_members_and_access_labels(self):
        text = ("struct alignas(16) P : Q {\n public:\n  std::function<void()> cb_ = [] {\n    go();\n  };\n"
                "  P() : Q{1} {}\n protected:\n  int a_[2]{1, 2};\n  class In {\n    int w() { return 0; }\n  };\n};\n")
        self.assertEqual(functions(text), [("cb_", 3, 3), ("P", 6, 1), ("w", 10, 1)])

    def test_extern_c_block(self):
        self.assertEqual(functions('extern "C" {\nint c_api(void) { return 0; }\n}\n'), [("c_api", 2, 1)])

    def test_macro_with_a_block_is_a_function(self):
        self.assertEqual(functions("PYBIND11_MODULE(mod, m) {\n  m.def();\n}\n"), [("PYBIND11_MODULE", 1, 3)])


class Violations(unittest.TestCase):
    def test_limits(self):
        self.assertEqual(check_sizes.violations("a.cpp", "void f() {\n" + body(78) + "}\n"), [])
        self.assertEqual(check_sizes.violations("a.cpp", "void f() {\n" + body(79) + "}\n"),
                         ["a.cpp:1: function f is 81 lines (limit 80)"])
        self.assertEqual(check_sizes.violations("big.h", "int x;\n" * 450), [])
        self.assertEqual(check_sizes.violations("big.h", "int x;\n" * 451), ["big.h: file is 451 lines (limit 450)"])

    def test_exit_codes_and_output(self):
        with tempfile.TemporaryDirectory() as tmp:
            good, bad = Path(tmp, "good.cpp"), Path(tmp, "bad.cpp")
            good.write_text("int f() { return 1; }\n")
            bad.write_text("namespace n {\n\nvoid Long::run() {\n" + body(81) + "}\n}\n")
            run = lambda *files: subprocess.run([sys.executable, str(SCRIPT), *files], cwd=tmp,
                                                capture_output=True, text=True)
            ok = run("good.cpp")
            self.assertEqual((ok.returncode, ok.stdout), (0, ""))
            fail = run("good.cpp", "bad.cpp")
            self.assertEqual((fail.returncode, fail.stdout),
                             (1, "bad.cpp:3: function Long::run is 83 lines (limit 80)\n"))


if __name__ == "__main__":
    unittest.main()
