# latex.t: --latex, the derivation as amsmath LaTeX (cli/latex.c).
#
# The expected LaTeX of section 1 was written by hand from the text
# derivation of each exercise (its numbers derived by hand in the
# comment above the test) and the transliteration rules of raycalc(1),
# LATEX: prose in \text{}, a step's number in \textbf{}, the text's
# column gaps as \quad, indented lines after \qquad, vectors of numbers
# as pmatrix columns, p/q as \frac{p}{q}, one align* block for the
# exercise, one per step, one for the closing lines.  KaTeX and pdflatex
# check the examples' output in tests/run.sh (section 4d).

# --- 1. one exercise per primitive ------------------------------------

# o=(0,2,-5) d=(0,0,1), unit sphere: a = 1, b = 2*(-5) = -10,
# c' = 0 + 4 + 25 - 1 = 28, disc = 100 - 112 = -12 < 0: a miss.
test latex-1.1 sphere: the steps of the text, as align* blocks
$ raycalc --latex sphere o=0,2,-5 d=0,0,1
> \begin{align*}
> &\text{ray--sphere}\quad r(t) = o + t\cdot d,\quad o = \begin{pmatrix}0\\ 2\\ -5\end{pmatrix},\quad d = \begin{pmatrix}0\\ 0\\ 1\end{pmatrix},\quad c = \begin{pmatrix}0\\ 0\\ 0\end{pmatrix},\quad r = 1
> \end{align*}
> \begin{align*}
> &\textbf{1.}\ \text{insert the ray into }|p - c|^2 = r^2:\quad a\cdot t^2 + b\cdot t + c' = 0 \\
> &\qquad a = d\cdot d\quad = 1 \\
> &\qquad b = 2\cdot d\cdot (o - c)\quad = -10 \\
> &\qquad c' = |o - c|^2 - r^2\quad = 28
> \end{align*}
> \begin{align*}
> &\textbf{2.}\ \text{discriminant}\quad \Delta  = b^2 - 4\cdot a\cdot c' = 100 - 112 = -12 < 0\quad \rightarrow \text{ no intersection}
> \end{align*}
> \begin{align*}
> &\text{miss: the ray does not meet the sphere}
> \end{align*}
? 1

# o=0 d=(1,1,0), n=(0,0,1) D=2: D - o.n = 2, d.n = 0: parallel.
test latex-1.2 plane: a parallel ray
$ raycalc --latex plane o=0,0,0 d=1,1,0 n=0,0,1 D=2
> \begin{align*}
> &\text{ray--plane}\quad r(t) = o + t\cdot d,\quad o = \begin{pmatrix}0\\ 0\\ 0\end{pmatrix},\quad d = \begin{pmatrix}1\\ 1\\ 0\end{pmatrix},\quad n = \begin{pmatrix}0\\ 0\\ 1\end{pmatrix},\quad D = 2
> \end{align*}
> \begin{align*}
> &\textbf{1.}\ \text{plane }p\cdot n = D,\quad D = 2
> \end{align*}
> \begin{align*}
> &\textbf{2.}\ \text{insert the ray:}\quad (o + t\cdot d)\cdot n = D\quad \Rightarrow \quad t = (D - o\cdot n) / (d\cdot n) \\
> &\qquad \text{numerator}\quad D - o\cdot n = 2 \\
> &\qquad \text{denominator}\quad d\cdot n\quad = 0
> \end{align*}
> \begin{align*}
> &\textbf{3.}\ d\cdot n = 0\text{ and }D - o\cdot n \ne  0:\text{ the ray is parallel to the plane}\quad \rightarrow \text{ no intersection}
> \end{align*}
> \begin{align*}
> &\text{miss: the ray never meets the plane}
> \end{align*}
? 1

# AB = (4,0,0), AC = (0,4,0): N = AB x AC = (0, 0, 16), D = A.N = 0,
# D - o.N = -16, d.N = 0: parallel to the plane.
test latex-1.3 triangle: a ray parallel to its plane
$ raycalc --latex triangle o=0,0,1 d=1,1,0 A=0,0,0 B=4,0,0 C=0,4,0
> \begin{align*}
> &\text{ray--triangle}\quad r(t) = o + t\cdot d,\quad o = \begin{pmatrix}0\\ 0\\ 1\end{pmatrix},\quad d = \begin{pmatrix}1\\ 1\\ 0\end{pmatrix},\quad A = \begin{pmatrix}0\\ 0\\ 0\end{pmatrix},\quad B = \begin{pmatrix}4\\ 0\\ 0\end{pmatrix},\quad C = \begin{pmatrix}0\\ 4\\ 0\end{pmatrix}
> \end{align*}
> \begin{align*}
> &\textbf{1.}\ \text{normal}\quad N = AB \times  AC = \begin{pmatrix}0\\ 0\\ 16\end{pmatrix}
> \end{align*}
> \begin{align*}
> &\textbf{2.}\ \text{plane}\quad N\cdot p = D,\quad D = A\cdot N = 0
> \end{align*}
> \begin{align*}
> &\textbf{3.}\ t = (D - o\cdot N) / (d\cdot N):\quad D - o\cdot N = -16,\quad d\cdot N = 0 \\
> &\qquad d\cdot N = 0:\text{ the ray is parallel to the triangle's plane}\quad \rightarrow \text{ no intersection}
> \end{align*}
> \begin{align*}
> &\text{miss: the ray never meets the triangle's plane}
> \end{align*}
? 1

# o=0 d=(1,1/2,1/4), [1,3]^3: x: t in [1, 3], y: [1/0.5, 3/0.5] = [2, 6],
# z: [1/0.25, 3/0.25] = [4, 12]; t_min = 4 (z) > t_max = 3 (x): a miss.
test latex-1.4 box: the slabs do not overlap
$ raycalc --latex box o=0,0,0 d=1,1/2,1/4 min=1,1,1 max=3,3,3
> \begin{align*}
> &\text{ray--box}\quad r(t) = o + t\cdot d,\quad o = \begin{pmatrix}0\\ 0\\ 0\end{pmatrix},\quad d = \begin{pmatrix}1\\ \frac{1}{2}\\ \frac{1}{4}\end{pmatrix},\quad \mathrm{min} = \begin{pmatrix}1\\ 1\\ 1\end{pmatrix},\quad \mathrm{max} = \begin{pmatrix}3\\ 3\\ 3\end{pmatrix}
> \end{align*}
> \begin{align*}
> &\textbf{1.}\ \text{slabs: }t_{\mathrm{at\_min}} = (\mathrm{min} - o)/d, t_{\mathrm{at\_max}} = (\mathrm{max} - o)/d; t_{\mathrm{near}} =\text{ the smaller, }t_{\mathrm{far}} =\text{ the larger} \\
> &\qquad x:\quad t_{\mathrm{at\_min}} = (1 - 0)/1 = 1\quad t_{\mathrm{at\_max}} = (3 - 0)/1 = 3\quad t_{\mathrm{near}} = 1\quad t_{\mathrm{far}} = 3 \\
> &\qquad y:\quad t_{\mathrm{at\_min}} = (1 - 0)/0.5 = 2\quad t_{\mathrm{at\_max}} = (3 - 0)/0.5 = 6\quad t_{\mathrm{near}} = 2\quad t_{\mathrm{far}} = 6 \\
> &\qquad z:\quad t_{\mathrm{at\_min}} = (1 - 0)/0.25 = 4\quad t_{\mathrm{at\_max}} = (3 - 0)/0.25 = 12\quad t_{\mathrm{near}} = 4\quad t_{\mathrm{far}} = 12
> \end{align*}
> \begin{align*}
> &\textbf{2.}\ t_{\mathrm{min}} = \max (t_{\mathrm{near}}) = 4 (z)\quad t_{\mathrm{max}} = \min (t_{\mathrm{far}}) = 3 (x)
> \end{align*}
> \begin{align*}
> &\textbf{3.}\ t_{\mathrm{min}} > t_{\mathrm{max}}\quad \rightarrow \text{ the slabs do not overlap: no intersection}
> \end{align*}
> \begin{align*}
> &\text{miss: the ray does not meet the box}
> \end{align*}
? 1

# axis z through 0, r=1, o=(-5,2,0) d=(1,0,0): (o-c)perp = (-5,2,0),
# d.w = 0, a = 1, b = 2*(-5) = -10, c' = 25 + 4 - 1 = 28, disc = -12.
test latex-1.5 cylinder: a miss
$ raycalc --latex cylinder o=-5,2,0 d=1,0,0 r=1
> \begin{align*}
> &\text{ray--cylinder}\quad r(t) = o + t\cdot d,\quad o = \begin{pmatrix}-5\\ 2\\ 0\end{pmatrix},\quad d = \begin{pmatrix}1\\ 0\\ 0\end{pmatrix},\quad \text{axis through }c = \begin{pmatrix}0\\ 0\\ 0\end{pmatrix}\text{ along }\begin{pmatrix}0\\ 0\\ 1\end{pmatrix},\quad r = 1
> \end{align*}
> \begin{align*}
> &\textbf{1.}\ \text{insert the ray into }|(p - c)^{\perp}|^2 = r^2 (^{\perp}:\text{ the part across the axis }\hat{w}):\quad a\cdot t^2 + b\cdot t + c' = 0 \\
> &\qquad (o - c)^{\perp} = \begin{pmatrix}-5\\ 2\\ 0\end{pmatrix},\quad d\cdot \hat{w} = 0 \\
> &\qquad a = d^{\perp}\cdot d^{\perp}\quad = 1 \\
> &\qquad b = 2\cdot d^{\perp}\cdot (o - c)^{\perp}\quad = -10 \\
> &\qquad c' = |(o - c)^{\perp}|^2 - r^2\quad = 28
> \end{align*}
> \begin{align*}
> &\textbf{2.}\ \text{discriminant}\quad \Delta  = b^2 - 4\cdot a\cdot c' = 100 - 112 = -12 < 0\quad \rightarrow \text{ no intersection}
> \end{align*}
> \begin{align*}
> &\text{miss: the ray does not meet the cylinder}
> \end{align*}
? 1

# D = c.n = 1 + 2 + 0 = 3, n.(c - o) = 3, n.d = 3: t = 1, p = (1,1,1),
# p - c = (0,-1,1), |p - c|^2 = 2 > r^2 = 1: outside the rim.
test latex-1.6 disk: the point outside the rim
$ raycalc --latex disk o=0,0,0 d=1,1,1 c=1,2,0 n=1,1,1 r=1
> \begin{align*}
> &\text{ray--disk}\quad r(t) = o + t\cdot d,\quad o = \begin{pmatrix}0\\ 0\\ 0\end{pmatrix},\quad d = \begin{pmatrix}1\\ 1\\ 1\end{pmatrix},\quad c = \begin{pmatrix}1\\ 2\\ 0\end{pmatrix},\quad n = \begin{pmatrix}1\\ 1\\ 1\end{pmatrix},\quad r = 1
> \end{align*}
> \begin{align*}
> &\textbf{1.}\ \text{the disk's plane through }c:\quad p\cdot n = D,\quad D = c\cdot n = 3
> \end{align*}
> \begin{align*}
> &\textbf{2.}\ \text{insert the ray:}\quad (o + t\cdot d)\cdot n = D\quad \Rightarrow \quad t = n\cdot (c - o) / (n\cdot d) \\
> &\qquad \text{numerator}\quad n\cdot (c - o) = 3 \\
> &\qquad \text{denominator}\quad n\cdot d\quad = 3
> \end{align*}
> \begin{align*}
> &\textbf{3.}\ t = 3 / 3 = 1
> \end{align*}
> \begin{align*}
> &\textbf{4.}\ \text{point}\quad p = o + t\cdot d = \begin{pmatrix}1\\ 1\\ 1\end{pmatrix}
> \end{align*}
> \begin{align*}
> &\textbf{5.}\ \text{inside the rim?}\quad |p - c|^2 \le  r^2 \\
> &\qquad p - c\quad = \begin{pmatrix}0\\ -1\\ 1\end{pmatrix} \\
> &\qquad |p - c|^2\quad = 2 \\
> &\qquad r^2\quad = 1 \\
> &\qquad 2 > 1\quad \rightarrow \text{ outside the disk}
> \end{align*}
> \begin{align*}
> &\text{miss: the ray meets the plane outside the disk}
> \end{align*}
? 1

# n = u x v = (0,0,8), D = 0, D - n.o = -24, n.d = -8: t = 3, p = (5,1,0);
# w = n/(n.n) = (0,0,1/8); q x v = (0,0,10): alpha = 10/8 = 5/4 > 1;
# u x q = (0,0,4): beta = 4/8 = 1/2.
test latex-1.7 quad: alpha beyond 1, fractions as \frac
$ raycalc --latex quad o=5,1,3 d=0,0,-1 Q=0,0,0 u=4,0,0 v=0,2,0
> \begin{align*}
> &\text{ray--quad}\quad r(t) = o + t\cdot d,\quad o = \begin{pmatrix}5\\ 1\\ 3\end{pmatrix},\quad d = \begin{pmatrix}0\\ 0\\ -1\end{pmatrix},\quad Q = \begin{pmatrix}0\\ 0\\ 0\end{pmatrix},\quad u = \begin{pmatrix}4\\ 0\\ 0\end{pmatrix},\quad v = \begin{pmatrix}0\\ 2\\ 0\end{pmatrix}
> \end{align*}
> \begin{align*}
> &\textbf{1.}\ \text{plane}\quad n = u \times  v = \begin{pmatrix}0\\ 0\\ 8\end{pmatrix},\quad D = n\cdot Q = 0
> \end{align*}
> \begin{align*}
> &\textbf{2.}\ t = (D - n\cdot o) / (n\cdot d):\quad D - n\cdot o = -24,\quad n\cdot d = -8 \\
> &\qquad t = 3
> \end{align*}
> \begin{align*}
> &\textbf{3.}\ \text{point}\quad p = r(t) = \begin{pmatrix}5\\ 1\\ 0\end{pmatrix}
> \end{align*}
> \begin{align*}
> &\textbf{4.}\ \text{in the plane}\quad q = p - Q = \begin{pmatrix}5\\ 1\\ 0\end{pmatrix},\quad w = n / (n\cdot n) = \begin{pmatrix}0\\ 0\\ \frac{1}{8}\end{pmatrix} = \begin{pmatrix}0\\ 0\\ 0.125\end{pmatrix}
> \end{align*}
> \begin{align*}
> &\textbf{5.}\ \alpha  = w\cdot (q \times  v),\quad q \times  v = \begin{pmatrix}0\\ 0\\ 10\end{pmatrix}\quad \alpha  = \frac{5}{4} = 1.25 \\
> &\qquad \beta  = w\cdot (u \times  q),\quad u \times  q = \begin{pmatrix}0\\ 0\\ 4\end{pmatrix}\quad \beta  = \frac{1}{2} = 0.5 \\
> &\qquad \alpha  > 1\quad \rightarrow  p\text{ lies beyond the edge }\alpha  = 1 (Q + u\text{ to }Q + u + v):\text{ outside the quad}
> \end{align*}
> \begin{align*}
> &\text{miss: the ray meets the plane outside the quad}
> \end{align*}
? 1

# AB = (4,1), AC = (1,4), AP = (5,5); the denominator
# AC_x AB_y - AC_y AB_x = 1 - 16 = -15; l2 = (1*5 - 4*5)/(-15) = 1,
# l3 = (5*1 - 5*4)/(-15) = 1, l1 = 1 - 1 - 1 = -1 < 0: outside.
test latex-1.8 barycentric: 2D, outside
$ raycalc --latex barycentric A=1,1 B=5,2 C=2,5 p=6,6
> \begin{align*}
> &\text{barycentric}\quad P = \lambda _{1}\cdot A + \lambda _{2}\cdot B + \lambda _{3}\cdot C\text{ with }\lambda _{1} + \lambda _{2} + \lambda _{3} = 1,\quad A = \begin{pmatrix}1\\ 1\end{pmatrix},\quad B = \begin{pmatrix}5\\ 2\end{pmatrix},\quad C = \begin{pmatrix}2\\ 5\end{pmatrix},\quad P = \begin{pmatrix}6\\ 6\end{pmatrix}
> \end{align*}
> \begin{align*}
> &\textbf{1.}\ AB = B - A = \begin{pmatrix}4\\ 1\end{pmatrix},\quad AC = C - A = \begin{pmatrix}1\\ 4\end{pmatrix},\quad AP = P - A = \begin{pmatrix}5\\ 5\end{pmatrix}
> \end{align*}
> \begin{align*}
> &\textbf{2.}\ \lambda _{2} = (AC_{x}\cdot AP_{y} - AC_{y}\cdot AP_{x}) / (AC_{x}\cdot AB_{y} - AC_{y}\cdot AB_{x}) = -15 / (-15) = 1
> \end{align*}
> \begin{align*}
> &\textbf{3.}\ \lambda _{3} = (AP_{x}\cdot AB_{y} - AP_{y}\cdot AB_{x}) / (AC_{x}\cdot AB_{y} - AC_{y}\cdot AB_{x}) = -15 / (-15) = 1
> \end{align*}
> \begin{align*}
> &\textbf{4.}\ \lambda _{1} = 1 - \lambda _{2} - \lambda _{3} = -1
> \end{align*}
> \begin{align*}
> &\textbf{5.}\ \lambda _{1} < 0\quad \rightarrow  P\text{ is outside the triangle, beyond edge }BC
> \end{align*}
> \begin{align*}
> &\text{outside: }\lambda  = \begin{pmatrix}-1\\ 1\\ 1\end{pmatrix}
> \end{align*}
? 1

# --- 2. exact values, the document, the options -----------------------

# o=(0,1/2,-5) d=(0,0,1) c=0 r=5/2: a = 1, b = -10, c' = 1/4 + 25 - 25/4
# = 19, disc = 100 - 76 = 24, t = (10 -+ 2 sqrt 6)/2 = 5 -+ sqrt 6;
# p1 = (0, 1/2, -sqrt 6); n1 = (p1 - c)/r = (0, 1/5, -2 sqrt 6/5).
test latex-2.1 --exact: square roots as \sqrt, k sqrt m / q as \frac
$ raycalc --latex --exact sphere o=0,1/2,-5 d=0,0,1 r=5/2
~ r = \frac{5}{2}
~ t_{1} = 5 - \sqrt{6} \approx  2.550510257216822\quad t_{2} = 5 + \sqrt{6} \approx  7.449489742783178
~ p_{1} = \begin{pmatrix}0\\ \frac{1}{2}\\ -\sqrt{6}\end{pmatrix} \approx  \begin{pmatrix}0\\ 0.5\\ -2.449489742783178\end{pmatrix}
~ \hat{n}_{1} = \begin{pmatrix}0\\ \frac{1}{5}\\ -\frac{2\sqrt{6}}{5}\end{pmatrix}
~ (-b \mp  \sqrt{\Delta}) / (2\cdot a)
? 0

# The unit sphere from (0,0,-5): t = 4 and 6.
test latex-2.2 --standalone: a whole document around the same blocks
$ raycalc --latex --standalone sphere o=0,0,-5 d=0,0,1 | sed -n '1,9p;$p'
> \documentclass[fleqn]{article}
> \usepackage{amsmath}
> \setlength{\mathindent}{0pt}
> \setlength{\oddsidemargin}{0pt}
> \setlength{\textwidth}{\paperwidth}
> \addtolength{\textwidth}{-2in}
> \begin{document}
> \begin{align*}
> &\text{ray--sphere}\quad r(t) = o + t\cdot d,\quad o = \begin{pmatrix}0\\ 0\\ -5\end{pmatrix},\quad d = \begin{pmatrix}0\\ 0\\ 1\end{pmatrix},\quad c = \begin{pmatrix}0\\ 0\\ 0\end{pmatrix},\quad r = 1
> \end{document}
? 0

test latex-2.3 the fragment is the document's body
$ a=$(raycalc --latex --standalone sphere o=0,0,-5 d=0,0,1 | sed '1,7d;$d'); b=$(raycalc --latex sphere o=0,0,-5 d=0,0,1); [ -n "$a" ] && [ "$a" = "$b" ] && echo same
> same
? 0

# The error bounds of --errors, 1.1e-30 and 1.6e-30 in the text, as
# powers of ten.
test latex-2.4 --errors: the bounds as \pm m\times 10^{e}
$ raycalc --latex --errors sphere o=0,0,-5 d=0,0,1
~ t_{1} = 4 \pm  1.1\times 10^{-30}\quad t_{2} = 6 \pm  1.6\times 10^{-30}
? 0

test latex-2.5 --ascii changes nothing: LaTeX is ASCII already
$ a=$(raycalc --latex --ascii sphere o=0,0,-5 d=0,0,1); b=$(raycalc --latex sphere o=0,0,-5 d=0,0,1); [ -n "$a" ] && [ "$a" = "$b" ] && echo same; LC_ALL=C raycalc --latex --exact sphere o=0,1/2,-5 d=0,0,1 r=5/2 | grep -c 'sqrt{6}'
> same
> 4
? 0

test latex-2.6 every byte is ASCII
$ raycalc --latex --exact triangle o=0,0,0 d=1,1,2 A=1,0,0 B=0,1,0 C=0,0,1 | LC_ALL=C grep -c '[^ -~]'
> 0
? 1

# --- 3. refusals: one line, exit 2, nothing on stdout ------------------

test latex-3.1 bad input
$ raycalc --latex sphere o=0,0,-5 d=0,0,1 r=-1
! raycalc: r=-1: radius must be positive
? 2

test latex-3.2 with --json
$ raycalc --latex --json sphere o=0,0,-5 d=0,0,1
! raycalc: --latex and --json: choose one output
? 2

test latex-3.3 with --brief
$ raycalc -q --latex sphere o=0,0,-5 d=0,0,1
! raycalc: --latex and --brief: choose one output
? 2

test latex-3.4 with --svg=-
$ raycalc --svg=- --latex sphere o=0,0,-5 d=0,0,1
! raycalc: --latex and --svg=-: both would write stdout (give --svg a file)
? 2

test latex-3.5 in batch mode
$ raycalc --latex --batch sphere
! raycalc: --latex and --batch: a write-up is of one exercise, not of a batch
? 2

test latex-3.6 in scene mode
$ raycalc --latex scene tests/scenes/basic.scene o=0,0,-10 d=0,0,1
! raycalc: --latex: a write-up is of one exercise, not in scene mode (raycalc --latex PRIMITIVE ...)
? 2

test latex-3.7 --standalone alone
$ raycalc --standalone sphere o=0,0,-5 d=0,0,1
! raycalc: --standalone: a whole LaTeX document, only with --latex
? 2

test latex-3.8 with --svg=FILE: the picture into the file, the LaTeX on stdout
$ raycalc --latex --svg=p.svg sphere o=0,0,-5 d=0,0,1 | sed -n 1p; grep -c 'class="hit"' p.svg; rm -f p.svg
> \begin{align*}
> 2
? 0

# The header echoes each value as typed: 1E3 and 1/2 stay what they
# are, in LaTeX's notation (o = (0, 0, -5), d = (0, 0, 1000)).
test latex-2.7 numbers as typed in the header
$ raycalc --latex sphere o=0,0,-5 d=0,0,1E3 r=1/2 | sed -n 2p
> &\text{ray--sphere}\quad r(t) = o + t\cdot d,\quad o = \begin{pmatrix}0\\ 0\\ -5\end{pmatrix},\quad d = \begin{pmatrix}0\\ 0\\ 1\times 10^{3}\end{pmatrix},\quad c = \begin{pmatrix}0\\ 0\\ 0\end{pmatrix},\quad r = \frac{1}{2}
? 0
