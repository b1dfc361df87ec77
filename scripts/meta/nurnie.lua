---@meta nurnie
-- LuaLS annotations of what the engine registers in C — the `nurnie` module
-- and its userdata types — and of the tables a style, a rule and a pack
-- manifest are, so that an editor completes and checks them. The modules in
-- scripts/nurnie/*.lua carry their own annotations. Never run: `---@meta`
-- tells the language server these are declarations. docs/styles.md, "Editor
-- support", says how to point an editor here; tests/cli/test_api_docs.sh
-- checks that every binding the engine registers is declared.

---A rectangle in a node's local coordinates: `{u0, v0, u1, v1}`, u0 < u1, v0 < v1.
---@alias nurnie.Rect number[]

---A point of a pipe path: `{s, t}`.
---@alias nurnie.Point number[]

---Options of the Mesh primitives.
---@class nurnie.MeshOpts
---@field base? number height the primitive stands on (default 0)
---@field material? string material name, 1-63 of `A-Z a-z 0-9 _ . -` (default: the primitive's kind)
---@field segments? integer sides of a round primitive
---@field inset? number plate: half the width of the panel line
---@field depth? number plate: its thickness
---@field height? number tube, collar: the height of the axis above the surface

---@class nurnie
---@field version string the engine's version, as `nurnie --version` prints it
local nurnie = {}

---The random stream for (seed, node, phase): the same key gives the same numbers in every process.
---@param seed integer
---@param node? string
---@param phase? string
---@return nurnie.Rng
function nurnie.rng(seed, node, phase) end

---`message` with the call stack below it, for error handlers that add context.
---@param message string
---@param level? integer
---@return string
function nurnie.traceback(message, level) end

---A mesh of its own (identity transform), for tests and experiments.
---@param name string
---@return nurnie.Mesh
function nurnie.mesh(name) end

---A layout record of its own.
---@return nurnie.Layout
function nurnie.layout() end

---A frame parsed from JSON text; nil and the loader's message when it is not one.
---@param json string
---@param name? string the file name used in messages (default "frame.json")
---@return nurnie.Frame|nil
---@return string? message
function nurnie.frame(json, name) end

---A grid of cells as square as the size allows, fitting it exactly (paper §3.1).
---@param width number
---@param height number
---@param cell number the target cell size
---@param node? nurnie.Node an outlined node: the grid learns which cells its outline covers
---@return nurnie.Grid
function nurnie.grid(width, height, cell, node) end

---The part of a node's outline (frame format 2) in a rectangle; the rectangle itself for a node
---without an outline.
---@param node nurnie.Node
---@param r nurnie.Rect
---@return nurnie.Poly
function nurnie.clip_rect(node, r) end

---A polygon with holes: outer rings counter-clockwise, each followed by its holes (clockwise).
---@class nurnie.Poly
local Poly = {}

---@return number
function Poly:area() end

---@return number[][] rings, each {s1, t1, s2, t2, ...}
function Poly:rings() end

---The sub-panels of `rect` by T-junction splits (paper §3.1).
---@param rect nurnie.Rect
---@param params table split_scale, split_aspect, split_k, splits, min_panel, split_pick (optional, "percentile") (ctx.params will do)
---@param rng nurnie.Rng
---@return nurnie.Rect[]
function nurnie.split(rect, params, rng) end

---The sub-panels of a cell and of its mirror partner's, both in the node's coordinates.
---@param rect nurnie.Rect
---@param params table as nurnie.split, plus symmetric_split and symmetric_bias
---@param rng nurnie.Rng
---@return nurnie.Rect[] node
---@return nurnie.Rect[] partner
function nurnie.split_pair(rect, params, rng) end

---Which rectangle shares each whole side of each rectangle (paper §3.3, for the wedges): four
---lists, for the sides u0, u1, v0, v1; entry m of list s is the index in `rects` of the first
---rectangle whose opposite edge lies along side s of `rects[which[m]]` (coordinates equal to a
---millionth) and that spans all of it, or false. Without `which`, for every rectangle.
---@param rects nurnie.Rect[]
---@param which? integer[] indices into `rects`
---@return (integer|false)[][]
function nurnie.shared_sides(rects, which) end

---The planar map (doubly-connected edge list) of rectangles that tile a rectangle (paper §3.5).
---@param rects nurnie.Rect[]
---@return nurnie.PlanarMap
function nurnie.planar_map(rects) end

---The kitbash part of that name, or nil and a message naming the closest one.
---@param name string
---@return nurnie.Part|nil
---@return string? message
function nurnie.part(name) end

---The names of the run's parts (those with `tag`, if given), in name order.
---@param tag? string
---@return string[]
function nurnie.parts(tag) end

---A random stream (xoshiro256**, seeded by key). `math.random` draws from the job's.
---@class nurnie.Rng
local Rng = {}

---@return number x in [0, 1)
function Rng:float() end

---@param lo integer
---@param hi integer
---@return integer x in [lo, hi]
function Rng:int(lo, hi) end

---Uniform in [lo, hi); also `rng:range{lo, hi}`.
---@param lo number|number[]
---@param hi? number
---@return number
function Rng:range(lo, hi) end

---@param p number
---@return boolean true with probability p
function Rng:chance(p) end

---@generic T
---@param list T[]
---@return T one element, uniformly
function Rng:pick(list) end

---@generic T
---@param list T[]
---@return T[] the same list, shuffled in place
function Rng:shuffle(list) end

---A node's mesh chunk: everything is given in the node's local coordinates (s, t, h).
---@class nurnie.Mesh
local Mesh = {}

---A hull plate: a flat top at `depth`, inset by `inset`, bevelled down to the edge of `r`.
---@param r nurnie.Rect
---@param opts? nurnie.MeshOpts inset=, depth=, material=
function Mesh:plate(r, opts) end

---A hull plate over a polygon (a crossing cell's piece of an outline): its top inset by `inset`
---at `depth`, a step down to the panel line at 0.
---@param poly nurnie.Poly
---@param opts? nurnie.MeshOpts inset=, depth=, material=
function Mesh:poly_plate(poly, opts) end

---A box from `base` up by `height`.
---@param r nurnie.Rect
---@param height number
---@param opts? nurnie.MeshOpts base=, material=
function Mesh:cuboid(r, height, opts) end

---A wedge, tallest along `side`, dropping to `base` across `r`.
---@param r nurnie.Rect
---@param height number
---@param side "u0"|"u1"|"v0"|"v1"
---@param opts? nurnie.MeshOpts base=, material=
function Mesh:wedge(r, height, side, opts) end

---The cylinder inscribed in `r` (elliptic when `r` is not square).
---@param r nurnie.Rect
---@param height number
---@param opts? nurnie.MeshOpts base=, segments=, material=
function Mesh:cylinder(r, height, opts) end

---The cone inscribed in `r`.
---@param r nurnie.Rect
---@param height number
---@param opts? nurnie.MeshOpts base=, segments=, material=
function Mesh:cone(r, height, opts) end

---A four-sided pyramid on `r`.
---@param r nurnie.Rect
---@param height number
---@param opts? nurnie.MeshOpts base=, material=
function Mesh:pyramid(r, height, opts) end

---A kitbash part stretched onto `r`, from `base` up by `height`.
---@param part nurnie.Part
---@param r nurnie.Rect
---@param height number
---@param opts? nurnie.MeshOpts base=, material=
function Mesh:part(part, r, height, opts) end

---A round pipe along a path of points, with mitred bends.
---@param points nurnie.Point[]
---@param radius number
---@param opts? nurnie.MeshOpts height=, segments=, material=
function Mesh:tube(points, radius, opts) end

---A bolted collar on a pipe at (s, t), along direction (dir_s, dir_t).
---@param s number
---@param t number
---@param dir_s number
---@param dir_t number
---@param radius number
---@param length number
---@param opts? nurnie.MeshOpts height=, segments=, material=
function Mesh:collar(s, t, dir_s, dir_t, radius, length, opts) end

---A vertex; returns its index (from 1).
---@param s number
---@param t number
---@param h number
---@return integer
function Mesh:vertex(s, t, h) end

---A triangle or quad of vertex indices, counter-clockwise seen from outside.
---@param material string
---@param a integer
---@param b integer
---@param c integer
---@param d? integer
function Mesh:face(material, a, b, c, d) end

---The colour of a material in this mesh (its MTL Kd), each component in [0, 1].
---@param material string
---@param rgb number[] {r, g, b}
function Mesh:color(material, rgb) end

---A socket: a named point where a game attaches a thruster, a light or a turret
---(a glb's empty node socket_KIND_N with extras {kind, size, direction}).
---@param kind string 1 to 31 of A-Z a-z 0-9 _
---@param s number
---@param t number
---@param h number
---@param opts? {size?: number, dir?: number[]} size > 0 (default 1); dir {ds, dt, dh} (default {0, 0, 1})
function Mesh:socket(kind, s, t, h, opts) end

---@return integer vertices
---@return integer faces
function Mesh:counts() end

---@return string name the OBJ object name (the node's)
function Mesh:name() end

---One plate over the whole node (its outline, or its rectangle), for its coarsest level of detail.
---@param node nurnie.Node
---@param opts? nurnie.MeshOpts inset=, depth=, material=
function Mesh:node_plate(node, opts) end

---With --lod: the rank of the faces added from now on, 0 to 255 (254: the hull plates; 255: the
---coarsest level's faces alone), or 256 + r: faces standing in for rank r where it is dropped.
---@param r integer
function Mesh:lod_rank(r) end

---@return integer[] triangles per rank, rank r at r + 1 (512 entries, stand-ins from 257)
function Mesh:lod_histogram() end

---Level k keeps the ranks from cuts[k] up (255: the coarsest level's faces alone).
---@param cuts integer[] one per coarser level, never decreasing
function Mesh:lod_cuts(cuts) end

---@param k integer a level, 0 to 8
---@return integer triangles the triangles level k keeps
function Mesh:lod_triangles(k) end

---A read-only view of a frame node.
---@class nurnie.Node
---@field name string
---@field index integer its position in the frame file, from 1
---@field order integer its position among the nodes after halving, from 1
---@field pair_order integer the lower of its order and its mirror partner's (its order when unpaired)
---@field width number its extent along u
---@field height number its extent along v
---@field size number[] {width, height}
---@field origin number[] a corner, {x, y, z}
---@field u number[] the unit direction of its first edge
---@field v number[] the unit direction of its second edge
---@field normal number[] u x v: the side detail grows on
---@field tags string[]
---@field partner string|nil the name of its mirror partner
---@field primary boolean whether it runs the job of its pair
---@field half integer +1 / -1 for the halves of a node split by the mirror plane, else 0
---@field cut integer|nil a half's side on the mirror plane as a grid direction (0 +u, 1 +v, 2 -u, 3 -v), else nil
---@field outlined boolean whether it has an outline (frame format 2)
---@field hull boolean whether the frame marks it "hull": plates only
local Node = {}

---Its outline's rings (outer counter-clockwise, holes clockwise), each {s1, t1, s2, t2, ...};
---nil for a plain rectangle.
---@return number[][]|nil
function Node:outline() end

---@param tag string
---@return boolean
function Node:has_tag(tag) end

---World coordinates of a local point.
---@param s number
---@param t number
---@param h? number
---@return number x
---@return number y
---@return number z
function Node:point(s, t, h) end

---Where the mirror image of a local point lies in the partner's coordinates.
---@param s number
---@param t number
---@return number s
---@return number t
function Node:mirror_point(s, t) end

---The seams with other nodes: {other=, other_order=, other_pair_order=, angle= (degrees), segment={s0, t0, s1, t1}}.
---@return table[]
function Node:seams() end

---The frame's params for this node, as a fresh table.
---@return table
function Node:params() end

---A frame parsed by nurnie.frame.
---@class nurnie.Frame
local Frame = {}

---Its nodes, halves included, in order.
---@return nurnie.Node[]
function Frame:nodes() end

---@return "x"|"y"|"z"|"none"
function Frame:symmetry() end

---A grid of cells over a node.
---@class nurnie.Grid
local Grid = {}

---@return integer nu
---@return integer nv
function Grid:size() end

---@return number du
---@return number dv
function Grid:cell_size() end

---@param i integer
---@param j integer
---@return nurnie.Rect
function Grid:cell(i, j) end

---@param i integer
---@param j integer
---@return boolean
function Grid:is_edge(i, j) end

---@param i integer
---@param j integer
---@return boolean
function Grid:is_pattern(i, j) end

---How many cells a shape, given as {{di, dj}, ...}, would mark stamped at (i, j)
---under rule ("apart", the default, "touch" or "free"); false when it does not fit.
---@param shape integer[][]
---@param i integer
---@param j integer
---@param rule? string
---@return integer|false
function Grid:can_stamp(shape, i, j, rule) end

---Marks the shape's cells as pattern cells; how many it marked, false when it does not fit there.
---@param shape integer[][]
---@param i integer
---@param j integer
---@param rule? string
---@return integer|false
function Grid:stamp(shape, i, j, rule) end

---Bit 0 +u, 1 +v, 2 -u, 3 -v: which neighbours are pattern cells (beyond a border Grid:mirror
---names, the cell's own image).
---@param i integer
---@param j integer
---@return integer
function Grid:mask(i, j) end

---The neighbour class of a pattern cell (its neighbours as Grid:mask counts them) and its
---rotation in quarter turns.
---@param i integer
---@param j integer
---@return "none"|"one"|"opposite"|"adjacent"|"three"|"four" class
---@return integer rotation
function Grid:class(i, j) end

---The directions (bits as Grid:mask's) beyond whose border lies the grid's own mirror image, as
---node.cut gives on a half: there a cell's neighbour is its image, for masks, classes and the
---"apart" rule (a stamp keeps off the plane, as off its image). 0 by default.
---@param bits integer 0 to 15
---@return nurnie.Grid self
function Grid:mirror(bits) end

---How the node's outline covers the cell ("inside" everywhere on a plain node).
---@param i integer
---@param j integer
---@return "inside"|"crossing"|"outside"
function Grid:cover(i, j) end

---A crossing cell's part of the outline, or nil.
---@param i integer
---@param j integer
---@return nurnie.Poly|nil
function Grid:piece(i, j) end

---A side's layout record, for --layout and --dump-layout.
---@class nurnie.Layout
local Layout = {}

---@param rect nurnie.Rect
---@param pattern boolean
---@param edge boolean
---@param mask? integer
function Layout:cell(rect, pattern, edge, mask) end

---A sub-panel of the cell recorded last.
---@param rect nurnie.Rect
---@param blocked boolean
function Layout:panel(rect, blocked) end

---A routed pipe.
---@param points nurnie.Point[]
function Layout:pipe(points) end

---A cell an outline crosses, with its piece of the outline.
---@param rect nurnie.Rect
---@param piece nurnie.Poly
function Layout:hull_cell(rect, piece) end

---@return integer cells
---@return integer panels
function Layout:counts() end

---The planar map of a tiling, for routing pipes.
---@class nurnie.PlanarMap
local PlanarMap = {}

---@return integer vertices
---@return integer edges
---@return integer faces the outer face included
function PlanarMap:counts() end

---@param e integer
---@return number x0
---@return number y0
---@return number x1
---@return number y1
function PlanarMap:edge(e) end

---The edges around rectangle i, counter-clockwise.
---@param i integer
---@return integer[]
function PlanarMap:edges_of(i) end

---Pipes never run along what rectangles i and j share.
---@param i integer
---@param j integer
function PlanarMap:exclude_between(i, j) end

---Pipes never run along any side of rectangle k (from 1), or with k = 0 along the map's border.
---@param k integer
function PlanarMap:exclude_face(k) end

---@param e integer
---@return boolean
function PlanarMap:is_excluded(e) end

---Routes from the source edge to each destination (Dijkstra, with a bend penalty).
---@param source_edge integer
---@param destination_edges integer[]
---@param bend_penalty? number
---@return nurnie.Point[][] one path per destination (empty when unreachable)
function PlanarMap:pipe_tree(source_edge, destination_edges, bend_penalty) end

---One part of the run's kitbash library (read-only).
---@class nurnie.Part
---@field name string
---@field tags string[]
---@field aspect number its height over its larger footprint side
---@field footprint number[] its original {width, depth}
---@field height number its original height
---@field tops {rect: nurnie.Rect, height: number}[] flat regions in the unit footprint
---@field vertices integer
---@field faces integer

---What a style file returns.
---@class nurnie.Style
---@field name? string
---@field description? string one line, shown by `nurnie styles`
---@field version? string
---@field packs? string[] rule packs, "pack" or "pack.rule"
---@field params? table<string, number|boolean|string|number[]> every parameter, with its default
---@field materials? table<string, number[]> material colours, {r, g, b}
---@field node? fun(ctx: nurnie.Context) runs first, per job
---@field phases fun(ctx: nurnie.Context)[] run in order, per job

---What every phase gets.
---@class nurnie.Context
---@field params table the merged parameters
---@field node nurnie.Node
---@field partner nurnie.Node|nil
---@field mesh nurnie.Mesh
---@field partner_mesh nurnie.Mesh|nil
---@field layout nurnie.Layout
---@field partner_layout nurnie.Layout|nil
---@field rng nurnie.Rng
---@field seed integer
---@field style nurnie.Style
---@field rules table[] the rules of the style's packs
---@field stream fun(self: nurnie.Context, phase: string): nurnie.Rng

---A shape that rules rewrite (see nurnie.shape).
---@class nurnie.Shape
---@field kind "cuboid"|"cylinder"|"cone"|"pyramid"|"wedge"|string a kind of shape (nurnie.kinds)
---@field rect nurnie.Rect
---@field base number
---@field height number
---@field depth integer
---@field material? string
---@field high? "u0"|"u1"|"v0"|"v1"
---@field segments? integer
---@field final? boolean

---A substitution rule.
---@class nurnie.Rule
---@field name string a word; "pack.name" in statistics
---@field kind "cuboid"|"cylinder"|"cone"|"pyramid"|"wedge"|string the kind of shape it rewrites
---@field weight? number its chance among the rules that apply (default 1)
---@field condition? fun(s: nurnie.Shape, ctx: nurnie.Context): boolean
---@field apply fun(s: nurnie.Shape, ctx: nurnie.Context, rng: nurnie.Rng): nurnie.Shape[]

---A row of the registry of nurnie kinds (see nurnie.kinds).
---@class nurnie.Kind
---@field name string a word: the `kind` of its nurnies and shapes
---@field emit fun(mesh: nurnie.Mesh, s: table, base: number, height: number, ctx: nurnie.Context|nil)
---@field shape? boolean a kind of shape: rules may make it and rewrite it
---@field rewritten? boolean the rules phase rewrites the placed ones
---@field fill? boolean fill_primitives may name it
---@field round? boolean it takes segments
---@field fields? table<string, string[]> the fields a shape of it must carry, and their values
---@field material? string the parameter it is painted from, such as "nurnie_material"
---@field hull? boolean it stands on the hull in place of its plate
---@field covers_edges? boolean its plate's edges carry no rivets
---@field stand? fun(n: table, plate: number): number, number where a placed one stands: base, height

---What a pack's pack.lua returns.
---@class nurnie.Pack
---@field name string the pack's folder name
---@field version string such as "1.0.0"
---@field description string one line
---@field engine? string the oldest nurnie it runs on, such as "0.1"
---@field rules? nurnie.Rule[]
---@field kinds? nurnie.Kind[] nurnie kinds, registered when the pack loads
---@field parts? string a kitbash folder inside the pack
---@field styles? string[] names of the files in the pack's styles/ folder

return nurnie
