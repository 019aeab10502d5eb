"""The scene reader: node primitives that know the scene read so far.

A :class:`SceneReader` adds to the shape checks of :class:`~.nodes.NodeReader` the
checks that need declared names: a reference to a point or a body, the bodies a
force acts on, and a vector (its components, its frame, its origin point).
"""

from __future__ import annotations

from ..load import Mapping, Node, Scalar, Sequence, quote
from .nodes import NodeReader, did_you_mean, listing, spell_out
from .objects import INERTIAL, Scene, VectorSpec

VECTOR_KEYS = ("in", "from", "components")  # ``from`` for points only


class SceneReader(NodeReader):
    """Checks nodes against the scene built so far (declared frames, points, bodies)."""

    def point_ref(self, node: Scalar, scene: Scene, what: str) -> bool:
        """Whether ``node`` names a declared point (else an error with the points there are);
        a Greek letter in it is spelt out, as in the declaration (``Π`` is ``Pi``)."""
        spell_out(node)
        if node.text in scene.points:
            return True
        self.error(
            node,
            f"{what} {quote(node.text)} is not a declared point"
            + (
                did_you_mean(node.text, list(scene.points))
                or f" (points: {listing(list(scene.points)) or 'none'})"
            ),
        )
        return False

    def body_ref(self, node: Scalar | None, scene: Scene, what: str) -> bool:
        """Whether ``node`` names a declared body (its Greek letters spelt out)."""
        if node is None:
            return False
        spell_out(node)
        if node.text in scene.bodies:
            return True
        hint = did_you_mean(node.text, list(scene.bodies))
        if node.kind == "bool" and not node.quoted:
            hint += " (YAML 1.1 would read this word as a boolean; fbdcheck keeps it as text)"
        self.error(node, f"{what} {quote(node.text)} is not a declared body{hint}")
        return False

    def acted_on(
        self, spec: Mapping, key: Scalar, scene: Scene, what: str, count: int = 2
    ) -> list[Scalar] | None:
        """The bodies a force or spring acts on: ``body: B`` or ``between: [A, B]``."""
        body, between = spec.get("body"), spec.get("between")
        if (body is None) == (between is None):
            self.error(
                key,
                f"{what} {quote(key.text)} needs body: B, or between: [A, B] for an "
                "interaction (not both)",
            )
            return None
        if body is not None:
            b = self.scalar(body, "body")
            return [b] if b is not None and self.body_ref(b, scene, "body") else None
        assert between is not None  # exactly one of body and between is given
        named = [self.scalar(n, "a body") for n in self.sequence(between, "between")]
        items = [i for i in named if i is not None]
        if len(named) != count or len(items) != len(named):
            self.error(between, f"between: names exactly {count} bodies, like [A, B]")
            return None
        if items[0].text == items[1].text:
            self.error(between, "between: names the same body twice")
            return None
        return items if all(self.body_ref(i, scene, "between") for i in items) else None

    def vector(
        self,
        node: Node | None,
        what: str,
        at: Node,
        scene: Scene | None = None,
        point: bool = False,
    ) -> VectorSpec | None:
        """``[x, y(, z)]``, or ``{in: B, components: [...]}`` (points also ``from: P``)."""
        if node is None:
            self.error(at, f"{what} is missing")
            return None
        n = scene.dimension if scene is not None else 2
        frame = origin = None
        if isinstance(node, Mapping) and scene is not None:
            placed = self.placement(node, what, scene, point)
            if placed is None:
                return None
            frame, origin, node = placed
        if not isinstance(node, Sequence):
            self.error(node, f"{what} must be a list of components like [Fx, Fy]")
            return None
        if len(node.items) != n:
            example = "[x, y]" if n == 2 else "[x, y, z]"
            kind = "a planar vector" if n == 2 else "a 3D vector"
            self.error(
                node,
                f"{what} has {len(node.items)} component{'s' if len(node.items) != 1 else ''}; "
                f"{kind} has {n}: {example}",
            )
            return None
        parts = [self.scalar(item, f"a component of {what}") for item in node.items]
        if any(p is None for p in parts):
            return None
        return VectorSpec(parts, node, frame, origin)  # type: ignore[arg-type]

    def placement(
        self, node: Mapping, what: str, scene: Scene, point: bool
    ) -> tuple[Scalar | None, Scalar | None, Node] | None:
        """``{in: B, from: P, components: [...]}``: the frame, the origin, the components."""
        self.keys(node, VECTOR_KEYS if point else VECTOR_KEYS[:1] + VECTOR_KEYS[2:], what)
        frame = self.scalar(node.get("in"), "in")
        origin = self.scalar(node.get("from"), "from")
        for name in (frame, origin):  # a Greek letter spelt out, as where it is declared
            if name is not None:
                spell_out(name)
        if frame is not None and frame.text != INERTIAL and frame.text not in scene.frames:
            hint = did_you_mean(frame.text, [INERTIAL, *scene.frames])
            self.error(frame, f"{quote(frame.text)} is not a declared frame{hint}")
            return None
        if origin is not None and origin.text not in scene.points:
            self.error(
                origin,
                f"from: {quote(origin.text)} is not a point declared above"
                + did_you_mean(origin.text, list(scene.points)),
            )
            return None
        components = node.get("components")
        if components is None:
            self.error(node, f"{what} needs components: [...]")
            return None
        return frame, origin, components
