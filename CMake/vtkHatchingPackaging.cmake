# CPack: see the next commit
