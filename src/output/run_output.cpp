namespace granbox {}
