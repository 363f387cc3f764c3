# LCM runtime, translators and process binaries.
