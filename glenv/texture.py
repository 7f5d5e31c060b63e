"""Texture objects (issue 3 fills this in): names, images, formats, parameters, binding."""


class TextureRegistry:
    """The context's texture objects by name; name 0 is each target's default object."""

    def __init__(self, context):
        self.context = context
        self.objects = {}

    def resolve(self, target, name):
        """The object bound as `name` on `target`, or None when it has no image yet."""
        return self.objects.get((target, name))

    def release(self):
        self.objects.clear()
